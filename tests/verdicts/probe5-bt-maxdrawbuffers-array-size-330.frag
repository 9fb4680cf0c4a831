// float a[gl_MaxDrawBuffers]: a built-in constant as an array size. GLSL 3.30 §7.4 "Built-In Constants"
// mesa: accept
#version 330
out vec4 c;
void main() {
    float a[gl_MaxDrawBuffers];
    a[0] = 1.0;
    c = vec4(a[0]);
}
