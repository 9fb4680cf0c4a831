// An output block in a fragment shader is an error (fragment outputs cannot be blocks). GLSL 1.50 §4.3.7
// mesa: reject: 0:4(1): error: `out' interface block is not allowed for a fragment shader
#version 150
out O { vec4 color; };
void main() { color = vec4(1.0); }
