// textureSize(sampler2DShadow, int) returns ivec2. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 330
out vec4 c;
uniform sampler2DShadow s;
void main() {
    ivec2 z = textureSize(s, 0);
    c = vec4(vec2(z), 0.0, 1.0);
}
