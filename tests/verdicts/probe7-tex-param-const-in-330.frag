// A sampler as a `const in` parameter. GLSL 3.30 §6.1.1 "Function Calling Conventions"
// mesa: accept
#version 330
out vec4 c;
uniform sampler2D s;
vec4 look(const in sampler2D t) { return texture(t, vec2(0.5)); }
void main() {
    c = look(s);
}
