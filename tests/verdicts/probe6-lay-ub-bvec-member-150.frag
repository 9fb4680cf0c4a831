// A uniform block holding a `bvec3`. GLSL 1.50 §4.3.7
// mesa: accept
#version 150
uniform B { bvec3 f; };
out vec4 color;
void main() { color = vec4(f, 1.0); }
