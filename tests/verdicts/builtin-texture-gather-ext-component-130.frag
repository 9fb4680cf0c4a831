// GL_ARB_texture_gather has no component argument (that comes with GLSL 4.00 or GL_ARB_gpu_shader5)
// mesa: reject: 0:9(11): error: no matching function for call to `textureGather(sampler2D, vec2, int)'; candidates are:
#version 130
#extension GL_ARB_texture_gather : require
uniform sampler2D s;
in vec2 p;
out vec4 colour;
void main() {
    colour = textureGather(s, p, 1);
}
