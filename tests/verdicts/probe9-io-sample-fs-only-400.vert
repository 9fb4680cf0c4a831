// `sample in` in the fragment shader, no auxiliary qualifier in the vertex shader (GLSL 4.00 §4.3.9: auxiliary storage need not match? Mesa).
// mesa: reject: error: vertex shader output `v' lacks sample qualifier, but fragment shader input has sample qualifier
#version 400
out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
