// A uniform struct with a sampler member. GLSL 3.30 §4.1.7 "Samplers"
// mesa: accept
#version 330
out vec4 c;
struct S { sampler2D t; vec2 uv; };
uniform S u;
void main() {
    c = texture(u.t, u.uv);
}
