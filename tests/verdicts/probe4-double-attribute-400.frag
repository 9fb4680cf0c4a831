// The fragment stage of probe4-double-attribute-400.vert.
// mesa: ?
#version 400
out vec4 c;
void main() { c = vec4(1.0); }
