// Matching output/input blocks (GLSL 1.50 §4.3.7).
// mesa: accept
#version 150
out Data { vec4 v; } d;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    d.v = vec4(1.0);
}
