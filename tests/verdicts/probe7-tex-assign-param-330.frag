// Assigning to a sampler parameter (samplers are not l-values, not even parameters). GLSL 3.30 §4.1.7 "Samplers"
// mesa: reject: 0:7(26): error: non-lvalue in assignment
#version 330
out vec4 c;
uniform sampler2D a;
uniform sampler2D b;
vec4 look(sampler2D t) { t = b; return texture(t, vec2(0.5)); }
void main() {
    c = look(a);
}
