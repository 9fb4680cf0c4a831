// A sampler as an `out` parameter: samplers are not l-values. GLSL 110 §4.1.7 "Samplers"
// mesa: reject: 0:5(15): error: out and inout parameters cannot contain opaque variables
#version 110
uniform sampler2D s;
void pick(out sampler2D t) { }
void main() {
    pick(s);
    gl_FragColor = texture2D(s, vec2(0.5));
}
