// Vertex shader inputs can be arrays only from GLSL 1.50. GLSL 1.40 §4.3.4 "Inputs"
// mesa: reject: 0:4(1): error: vertex shader input / attribute cannot have array type in GLSL 1.40 (GLSL 1.50 required)
#version 140
in vec4 p[2];
void main() {
    gl_Position = p[0];
}
