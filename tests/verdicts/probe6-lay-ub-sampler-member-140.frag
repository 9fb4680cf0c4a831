// A sampler inside a uniform block is an error. GLSL 1.40 §4.3.5
// mesa: reject: 0:4(23): error: uniform/buffer in non-default interface block contains opaque variable
#version 140
uniform B { sampler2D s; };
out vec4 color;
void main() { color = texture(s, vec2(0.5)); }
