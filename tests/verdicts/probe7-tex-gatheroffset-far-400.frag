// textureGatherOffset with offset -40, below gl_MinProgramTexelOffset and any gather offset range. GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2D s;
void main() {
    c = textureGatherOffset(s, vec2(0.5), ivec2(-40, 0));
}
