// `varying` in the vertex shader, `in` in the fragment shader (varying deprecated in 1.30, removed in core 1.40+; GLSL §4.3.6).
// mesa: accept
#version 130
varying vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
