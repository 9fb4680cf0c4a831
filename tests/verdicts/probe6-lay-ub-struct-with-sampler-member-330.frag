// A struct holding a sampler inside a uniform block is an error. GLSL 3.30 §4.3.7
// mesa: reject: 0:5(15): error: uniform/buffer in non-default interface block contains opaque variable
#version 330
struct S { sampler2D t; };
uniform B { S s; };
out vec4 color;
void main() { color = texture(s.t, vec2(0.5)); }
