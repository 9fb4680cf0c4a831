// gl_SampleID is an `int` (GLSL 4.00 §7.1): integer arithmetic with it needs no conversion.
// mesa: accept
#version 400
out vec4 c;
void main() {
    int k = gl_SampleID + 1;
    c = vec4(float(k));
}
