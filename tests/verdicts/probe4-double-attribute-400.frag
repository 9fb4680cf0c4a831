// The fragment stage of probe4-double-attribute-400.vert.
// mesa: reject: 0:4(1): error: vertex shader input / attribute cannot have type `dvec3'
#version 400
out vec4 c;
void main() { c = vec4(1.0); }
