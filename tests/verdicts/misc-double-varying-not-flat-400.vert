// A double fragment input must be flat. GLSL 4.00 §4.3.4 "Inputs"
// mesa: reject: 0:4(1): error: if a fragment input is (or contains) a double, then it must be qualified with 'flat'
#version 400
in vec4 p;
out double x;
void main() {
    x = double(p.x);
    gl_Position = p;
}
