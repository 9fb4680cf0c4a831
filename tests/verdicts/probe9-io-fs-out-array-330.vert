// A fragment output array `out vec4 o[2];` (GLSL §4.3.4).
// mesa: accept
#version 330
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
