// GL_ARB_gpu_shader5 brings textureGatherOffsets to 3.30. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
out vec4 c;
uniform sampler2D s;
const ivec2 offs[4] = ivec2[4](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 1));
void main() {
    c = textureGatherOffsets(s, vec2(0.5), offs);
}
