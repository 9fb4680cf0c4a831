// a parameter `float x[gl_MaxClipDistances]` sized by a built-in constant. GLSL 4.10 §7.3 "Built-In Constants"
// mesa: accept
#version 410
out vec4 c;
float f(float x[gl_MaxClipDistances]) { return x[0]; }
void main() {
    float a[gl_MaxClipDistances];
    a[0] = 2.0;
    c = vec4(f(a));
}
