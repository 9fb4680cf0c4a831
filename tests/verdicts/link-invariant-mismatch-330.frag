// The invariance of a vertex output and the fragment input it feeds must match. GLSL 3.30 §4.6.1 "The Invariant Qualifier"
// mesa: reject: error: vertex shader output `c' has invariant qualifier, but fragment shader input lacks invariant qualifier
#version 330
in vec4 c;
out vec4 colour;
void main() {
    colour = c;
}
