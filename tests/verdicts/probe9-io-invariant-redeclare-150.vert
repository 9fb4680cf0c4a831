// `invariant v;` redeclaring a previously declared output (GLSL §4.6.1).
// mesa: reject: error: vertex shader output `v' has invariant qualifier, but fragment shader input lacks invariant qualifier
#version 150
out vec4 v;
invariant v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
