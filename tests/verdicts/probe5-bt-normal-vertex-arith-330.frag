// gl_Normal and gl_Vertex are compatibility-profile inputs: not in the core profile. GLSL 3.30 §7.3 "Vertex Shader Built-In Attributes"
// mesa: reject: 0:5(21): error: `gl_Normal' undeclared
#version 330
out vec4 c;
void main() {
    c = vec4(1.0);
}
