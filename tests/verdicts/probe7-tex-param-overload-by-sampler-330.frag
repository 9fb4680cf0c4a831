// Functions overloaded on the sampler type of a parameter. GLSL 3.30 §6.1 "Function Definitions"
// mesa: accept
#version 330
out vec4 c;
uniform sampler2D a;
uniform sampler3D b;
vec4 look(sampler2D t) { return texture(t, vec2(0.5)); }
vec4 look(sampler3D t) { return texture(t, vec3(0.5)); }
void main() {
    c = look(a) + look(b);
}
