// `#pragma STDGL invariant(all)` in the vertex shader only (GLSL §4.6.1).
// mesa: reject: error: vertex shader output `v' has invariant qualifier, but fragment shader input lacks invariant qualifier
#version 410
in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
