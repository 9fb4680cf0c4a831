// float a[gl_MaxClipDistances], indexed by gl_MaxClipDistances - 1. GLSL 4.10 §7.3 "Built-In Constants"
// mesa: accept
#version 410
out vec4 c;
void main() {
    float a[gl_MaxClipDistances];
    a[gl_MaxClipDistances - 1] = 1.0;
    c = vec4(a[gl_MaxClipDistances - 1]);
}
