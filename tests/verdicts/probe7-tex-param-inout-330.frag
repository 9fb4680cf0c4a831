// A sampler as an `inout` parameter: samplers are not l-values. GLSL 330 §4.1.7 "Samplers"
// mesa: reject: 0:6(17): error: out and inout parameters cannot contain opaque variables
#version 330
out vec4 c;
uniform sampler2D s;
void pick(inout sampler2D t) { }
void main() {
    pick(s);
    c = texture(s, vec2(0.5));
}
