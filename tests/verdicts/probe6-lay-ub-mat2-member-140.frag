// A uniform block holding a `mat2`. GLSL 1.40 §4.3.5
// mesa: accept
#version 140
uniform B { mat2 m; };
out vec4 color;
void main() { color = vec4(m * vec2(1.0), 0.0, 1.0); }
