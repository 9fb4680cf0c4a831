// GL_ARB_texture_gather has no textureGatherOffsets (it comes with GL_ARB_gpu_shader5). ARB_texture_gather
// mesa: reject: 0:8(17): error: no function with name 'textureGatherOffsets'
#version 130
#extension GL_ARB_texture_gather : require
uniform sampler2D s;
const ivec2 offs[4] = ivec2[4](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 1));
void main() {
    gl_FragColor = textureGatherOffsets(s, vec2(0.5), offs);
}
