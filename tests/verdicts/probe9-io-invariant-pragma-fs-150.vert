// `#pragma STDGL invariant(all)` in the fragment shader (GLSL §4.6.1: allowed? fragment outputs).
// mesa: reject: 0:4(1): error: pragma `invariant(all)' cannot be used in a fragment shader.
#version 150
out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
