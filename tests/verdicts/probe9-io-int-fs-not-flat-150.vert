// An int fragment input without `flat` (GLSL 1.30 §4.3.4: integer fragment inputs must be qualified flat; compile error).
// mesa: reject: 0:4(1): error: if a fragment input is (or contains) an integer, then it must be qualified with 'flat'
#version 150
flat out int v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = 1;
}
