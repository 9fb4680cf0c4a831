// An interpolation qualifier on a uniform block member is an error. GLSL 3.30 §4.3.7
// mesa: reject: 0:4(23): error: interpolation qualifiers cannot be used with uniform interface blocks
#version 330
uniform B { flat vec4 a; };
out vec4 color;
void main() { color = a; }
