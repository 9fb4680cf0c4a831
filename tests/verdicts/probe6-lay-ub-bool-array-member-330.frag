// A uniform block holding a `bool` array read with a constant index. GLSL 3.30 §4.3.7
// mesa: accept
#version 330
uniform B { bool f[3]; };
out vec4 color;
void main() { color = vec4(f[2] ? 1.0 : 0.0); }
