// centroid on both sides (GLSL §4.3.9).
// mesa: accept
#version 130
centroid out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
