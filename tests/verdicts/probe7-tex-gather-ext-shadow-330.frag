// GL_ARB_texture_gather has no shadow forms of textureGather. ARB_texture_gather
// mesa: reject: 0:8(6): error: no matching function for call to `textureGather(sampler2DShadow, vec2, float)'; candidates are:
#version 330
#extension GL_ARB_texture_gather : require
out vec4 c;
uniform sampler2DShadow s;
void main() {
    c = textureGather(s, vec2(0.5), 0.5);
}
