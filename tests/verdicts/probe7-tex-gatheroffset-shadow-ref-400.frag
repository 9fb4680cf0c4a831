// textureGatherOffset(sampler2DShadow, vec2, float refZ, ivec2). GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2DShadow s;
void main() {
    c = textureGatherOffset(s, vec2(0.5), 0.5, ivec2(1));
}
