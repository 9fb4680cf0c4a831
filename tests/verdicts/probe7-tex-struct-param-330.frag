// A struct with a sampler member passed as an `in` parameter. GLSL 3.30 §4.1.7 "Samplers"
// mesa: accept
#version 330
out vec4 c;
struct S { sampler2D t; vec2 uv; };
uniform S u;
vec4 look(S x) { return texture(x.t, x.uv); }
void main() {
    c = look(u);
}
