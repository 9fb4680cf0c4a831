// textureOffset(sampler2DShadow, vec3, ivec2) returns float. GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 150
out vec4 c;
uniform sampler2DShadow s;
void main() {
    c = vec4(textureOffset(s, vec3(0.5), ivec2(1)));
}
