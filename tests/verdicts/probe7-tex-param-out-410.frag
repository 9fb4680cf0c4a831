// A sampler as an `out` parameter: samplers are not l-values. GLSL 410 §4.1.7 "Samplers"
// mesa: reject: 0:6(15): error: out and inout parameters cannot contain opaque variables
#version 410
out vec4 c;
uniform sampler2D s;
void pick(out sampler2D t) { }
void main() {
    pick(s);
    c = texture(s, vec2(0.5));
}
