// textureLodOffset(sampler2DShadow, vec3, float, ivec2) returns float. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 330
out vec4 c;
uniform sampler2DShadow s;
void main() {
    c = vec4(textureLodOffset(s, vec3(0.5), 0.0, ivec2(1)));
}
