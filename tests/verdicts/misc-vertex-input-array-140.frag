// A vertex shader input cannot be an array before 1.50. GLSL 1.40 §4.3.4 "Inputs" (vertex inputs cannot be
// arrays or structures)
// mesa: reject: 0:4(1): error: vertex shader input / attribute cannot have array type in GLSL 1.40 (GLSL 1.50 required)
#version 140
out vec4 FragColor;
void main() {
    FragColor = vec4(1.0);
}
