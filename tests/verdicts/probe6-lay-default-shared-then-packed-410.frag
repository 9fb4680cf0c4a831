// Two default declarations in a row, `shared` then `packed`: the later one applies. GLSL 4.10 §4.3.8.3
// mesa: accept
#version 410
layout(shared) uniform;
layout(packed) uniform;
uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
