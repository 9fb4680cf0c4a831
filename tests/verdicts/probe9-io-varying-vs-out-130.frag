// `varying` in the vertex shader, `in` in the fragment shader (varying deprecated in 1.30, removed in core 1.40+; GLSL §4.3.6).
// mesa: accept
#version 130
in vec4 v;
void main() {
    gl_FragColor = v;
}
