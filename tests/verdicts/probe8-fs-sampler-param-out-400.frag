// A sampler as an `out` parameter: samplers cannot be l-values (GLSL §4.1.7 "Samplers")
// mesa: reject: 0:6(15): error: out and inout parameters cannot contain opaque variables
#version 400
out vec4 c;
uniform sampler2D s;
void pick(out sampler2D t) { t = s; }
void main() { sampler2D t; pick(t); c = texture(t, vec2(0.5)); }
