// gl_FrontFacing passed to `float f(int x)`: no bool-to-int argument conversion. GLSL 3.30 §7.2 "Fragment Shader Special Variables"
// mesa: reject: 0:7(11): error: no matching function for call to `f(bool)'; candidates are:
#version 330
out vec4 c;
float f(int x) { return float(x); }
void main() {
    c = vec4(f(gl_FrontFacing));
}
