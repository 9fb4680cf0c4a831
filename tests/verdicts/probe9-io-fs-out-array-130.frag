// A fragment output array `out vec4 o[2];` (GLSL §4.3.4).
// mesa: accept
#version 130
out vec4 o[2];
void main() {
    o[0] = vec4(1.0);
    o[1] = vec4(0.5);
}
