// GL_ARB_gpu_shader5 alone brings textureGather (with component and shadow forms). ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
out vec4 c;
uniform sampler2DShadow s;
void main() {
    c = textureGather(s, vec2(0.5), 0.5);
}
