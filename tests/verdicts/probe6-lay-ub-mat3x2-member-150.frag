// A uniform block holding a `mat3x2`. GLSL 1.50 §4.3.7
// mesa: accept
#version 150
uniform B { mat3x2 m; };
out vec4 color;
void main() { color = vec4(m * vec3(1.0), 0.0, 1.0); }
