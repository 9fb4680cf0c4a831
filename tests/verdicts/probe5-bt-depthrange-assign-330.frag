// gl_DepthRange is a uniform: assigning to .near is an error. GLSL 3.30 §7.5 "Built-In Uniform State"
// mesa: reject: 0:6(2): error: assignment to read-only variable 'gl_DepthRange'
#version 330
out vec4 c;
void main() {
    gl_DepthRange.near = 0.0;
    c = vec4(1.0);
}
