// A sampler as an `out` parameter: samplers are not l-values. GLSL 130 §4.1.7 "Samplers"
// mesa: reject: 0:5(15): error: out and inout parameters cannot contain opaque variables
#version 130
uniform sampler2D s;
void pick(out sampler2D t) { }
void main() {
    pick(s);
    gl_FragColor = texture(s, vec2(0.5));
}
