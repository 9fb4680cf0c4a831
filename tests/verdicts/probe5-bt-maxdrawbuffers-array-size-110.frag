// float a[gl_MaxDrawBuffers]: a built-in constant as an array size. GLSL 1.10 §7.4 "Built-In Constants"
// mesa: accept
#version 110
void main() {
    float a[gl_MaxDrawBuffers];
    a[0] = 1.0;
    gl_FragColor = vec4(a[0]);
}
