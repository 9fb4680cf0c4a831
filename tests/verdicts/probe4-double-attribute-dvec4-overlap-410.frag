// The fragment stage of probe4-double-attribute-dvec4-overlap-410.vert.
// mesa: accept
#version 410
out vec4 c;
void main() { c = vec4(1.0); }
