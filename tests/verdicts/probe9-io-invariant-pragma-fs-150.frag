// `#pragma STDGL invariant(all)` in the fragment shader (GLSL §4.6.1: allowed? fragment outputs).
// mesa: reject: 0:4(1): error: pragma `invariant(all)' cannot be used in a fragment shader.
#version 150
#pragma STDGL invariant(all)
in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
