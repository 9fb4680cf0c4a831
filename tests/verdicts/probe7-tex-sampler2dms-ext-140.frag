// GL_ARB_texture_multisample brings sampler2DMS to 1.40. ARB_texture_multisample
// mesa: accept
#version 140
#extension GL_ARB_texture_multisample : require
out vec4 c;
uniform sampler2DMS s;
void main() {
    c = texelFetch(s, ivec2(0), 0);
}
