// gl_SampleID is read-only: passing it to an `inout int` parameter is an error. GLSL 4.10 §7.1 "Built-In Language Variables"
// mesa: reject: 0:7(4): error: function parameter 'inout x' references the read-only variable 'gl_SampleID'
#version 410
out vec4 c;
void h(inout int x) { x += 1; }
void main() {
    h(gl_SampleID);
    c = vec4(1.0);
}
