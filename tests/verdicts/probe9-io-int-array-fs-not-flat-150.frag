// An int array fragment input without flat (GLSL §4.3.4: error).
// mesa: reject: 0:4(1): error: if a fragment input is (or contains) an integer, then it must be qualified with 'flat'
#version 150
in int v[2];
out vec4 fragColor;
void main() {
    fragColor = vec4(float(v[0] + v[1]));
}
