// A uvec2 fragment input without `flat` (GLSL §4.3.4: error).
// mesa: reject: 0:4(1): error: if a fragment input is (or contains) an integer, then it must be qualified with 'flat'
#version 330
in uvec2 v;
out vec4 fragColor;
void main() {
    fragColor = vec4(vec2(v), 0.0, 1.0);
}
