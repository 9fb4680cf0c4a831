// float a[gl_MaxClipDistances], indexed by gl_MaxClipDistances - 1. GLSL 1.30 §7.4 "Built-In Constants"
// mesa: accept
#version 130
void main() {
    float a[gl_MaxClipDistances];
    a[gl_MaxClipDistances - 1] = 1.0;
    gl_FragColor = vec4(a[gl_MaxClipDistances - 1]);
}
