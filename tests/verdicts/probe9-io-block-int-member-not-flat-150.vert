// An int member in a fragment input block without flat (error).
// mesa: reject: 0:4(15): error: if a fragment input is (or contains) an integer, then it must be qualified with 'flat'
#version 150
out Data { flat int i; vec4 v; } d;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    d.i = 1; d.v = vec4(1.0);
}
