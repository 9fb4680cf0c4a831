// gl_InstanceID passed to `f(uint x)`: int-to-uint is implicit from 4.00 (§4.1.10). GLSL 3.30 §7.1 "Vertex Shader Special Variables"
// mesa: reject: 0:6(21): error: no matching function for call to `f(int)'; candidates are:
#version 330
float f(uint x) { return float(x); }
void main() {
    gl_Position = vec4(f(gl_InstanceID));
}
