// gl_PrimitiveID is an int: `gl_PrimitiveID * 2 - 1`. GLSL 1.50 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 150
out vec4 c;
void main() {
    int k = gl_PrimitiveID * 2 - 1;
    c = vec4(float(k));
}
