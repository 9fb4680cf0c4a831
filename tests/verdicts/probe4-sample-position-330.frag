// gl_SamplePosition is GLSL 4.00's: not declared in 3.30.
// mesa: reject: 0:6(11): error: `gl_SamplePosition' undeclared
#version 330
out vec4 c;
void main() {
    c = vec4(gl_SamplePosition, 0.0, 1.0);
}
