// A `dvec2` member of a uniform block in 4.00. GLSL 4.00 §4.3.7
// mesa: accept
#version 400
uniform B { dvec2 d; };
out vec4 color;
void main() { color = vec4(vec2(d), 0.0, 1.0); }
