// GL_ARB_gpu_shader5 allows a non-constant offset in textureGatherOffset. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
out vec4 c;
uniform sampler2D s;
uniform ivec2 o;
void main() {
    c = textureGatherOffset(s, vec2(0.5), o);
}
