// GL_ARB_gpu_shader5 adds the component argument of textureGather. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_texture_gather : require
#extension GL_ARB_gpu_shader5 : require
out vec4 c;
uniform sampler2D s;
void main() {
    c = textureGather(s, vec2(0.5), 2);
}
