// texture(usampler2D, vec2) returns uvec4, which does not convert to ivec4. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(2): error: initializer of type uvec4 cannot be assigned to variable of type ivec4
#version 330
out vec4 c;
uniform usampler2D s;
void main() {
    ivec4 r = texture(s, vec2(0.5));
    c = vec4(r);
}
