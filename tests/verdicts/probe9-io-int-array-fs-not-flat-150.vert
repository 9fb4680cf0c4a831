// An int array fragment input without flat (GLSL §4.3.4: error).
// mesa: reject: 0:4(1): error: if a fragment input is (or contains) an integer, then it must be qualified with 'flat'
#version 150
flat out int v[2];
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v[0] = 1; v[1] = 2;
}
