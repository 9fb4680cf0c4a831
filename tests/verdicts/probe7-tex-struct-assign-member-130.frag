// Assigning to the sampler member of a uniform struct (uniforms and samplers are read-only). GLSL 1.30 §4.1.7 "Samplers"
// mesa: reject: 0:8(2): error: assignment to read-only variable 'u'
#version 130
struct S { sampler2D t; };
uniform S u;
uniform sampler2D w;
void main() {
    u.t = w;
    gl_FragColor = texture(u.t, vec2(0.5));
}
