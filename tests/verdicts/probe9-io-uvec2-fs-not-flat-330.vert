// A uvec2 fragment input without `flat` (GLSL §4.3.4: error).
// mesa: reject: 0:4(1): error: if a fragment input is (or contains) an integer, then it must be qualified with 'flat'
#version 330
flat out uvec2 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = uvec2(1u);
}
