// A uniform struct with an array-of-samplers member, indexed with constants. GLSL 1.30 §4.1.7 "Samplers"
// mesa: accept
#version 130
struct S { sampler2D t[2]; float w; };
uniform S u;
void main() {
    gl_FragColor = texture(u.t[0], vec2(0.5)) * u.w + texture(u.t[1], vec2(0.5));
}
