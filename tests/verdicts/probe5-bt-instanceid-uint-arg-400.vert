// gl_InstanceID passed to `f(uint x)`: int-to-uint is implicit from 4.00 (§4.1.10). GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
float f(uint x) { return float(x); }
void main() {
    gl_Position = vec4(f(gl_InstanceID));
}
