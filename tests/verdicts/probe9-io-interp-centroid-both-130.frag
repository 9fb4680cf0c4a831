// centroid on both sides (GLSL §4.3.9).
// mesa: accept
#version 130
centroid in vec4 v;
void main() {
    gl_FragColor = v;
}
