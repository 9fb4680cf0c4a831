// flat on both sides for a vec4 (GLSL §4.3.9).
// mesa: accept
#version 130
flat in vec4 v;
void main() {
    gl_FragColor = v;
}
