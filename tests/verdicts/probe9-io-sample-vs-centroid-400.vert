// `sample out` in VS, `centroid in` in FS (GLSL 4.00).
// mesa: reject: error: vertex shader output `v' has sample qualifier, but fragment shader input lacks sample qualifier
#version 400
sample out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
