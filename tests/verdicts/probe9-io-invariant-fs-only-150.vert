// `invariant` on the fragment input only (GLSL §4.6.1: must match before 4.20).
// mesa: reject: error: vertex shader output `v' lacks invariant qualifier, but fragment shader input has invariant qualifier
#version 150
out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
