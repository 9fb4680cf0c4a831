// textureOffset(sampler2DArrayShadow, vec4, ivec2) in 4.10. GLSL 4.10 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 410
out vec4 c;
uniform sampler2DArrayShadow s;
void main() {
    c = vec4(textureOffset(s, vec4(0.5), ivec2(1)));
}
