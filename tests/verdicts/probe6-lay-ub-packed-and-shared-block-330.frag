// `layout(packed, shared)`: two packing qualifiers on one block; the last one wins (GLSL 3.30 §4.3.8 "when the same layout-qualifier-name occurs multiple times ... the last occurrence" applies within a kind)
// mesa: accept
#version 330
layout(packed, shared) uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
