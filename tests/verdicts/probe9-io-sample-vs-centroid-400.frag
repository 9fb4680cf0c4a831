// `sample out` in VS, `centroid in` in FS (GLSL 4.00).
// mesa: reject: error: vertex shader output `v' has sample qualifier, but fragment shader input lacks sample qualifier
#version 400
centroid in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
