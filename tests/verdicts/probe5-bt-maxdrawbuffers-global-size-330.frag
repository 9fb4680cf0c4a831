// a global `uniform vec4 u[gl_MaxDrawBuffers]` sized by a built-in constant. GLSL 3.30 §7.4 "Built-In Constants"
// mesa: accept
#version 330
out vec4 c;
uniform vec4 u[gl_MaxDrawBuffers];
void main() {
    c = u[gl_MaxDrawBuffers - 1];
}
