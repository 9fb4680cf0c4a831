// A sampler2DShadow argument to a sampler2D parameter has no matching function. GLSL 3.30 §6.1 "Function Definitions"
// mesa: reject: 0:8(6): error: no matching function for call to `look(sampler2DShadow)'; candidates are:
#version 330
out vec4 c;
uniform sampler2DShadow s;
vec4 look(sampler2D t) { return texture(t, vec2(0.5)); }
void main() {
    c = look(s);
}
