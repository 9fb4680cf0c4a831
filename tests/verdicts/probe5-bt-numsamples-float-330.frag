// gl_NumSamples is GLSL 4.00's: not declared in 3.30. GLSL 3.30 §7.5 "Built-In Uniform State"
// mesa: reject: 0:6(18): error: `gl_NumSamples' undeclared
#version 330
out vec4 c;
void main() {
    float n = float(gl_NumSamples) / 4.0;
    c = vec4(n);
}
