// An int member in a fragment input block without flat (error).
// mesa: reject: 0:4(15): error: if a fragment input is (or contains) an integer, then it must be qualified with 'flat'
#version 150
in Data { int i; vec4 v; } d;
out vec4 fragColor;
void main() {
    fragColor = d.v * float(d.i);
}
