// A `const` uniform block member is an error. GLSL 3.30 §4.3.7
// mesa: reject: 0:4(25): error: const storage qualifier cannot be applied to struct or interface block members
#version 330
uniform B { const float f; };
out vec4 color;
void main() { color = vec4(f); }
