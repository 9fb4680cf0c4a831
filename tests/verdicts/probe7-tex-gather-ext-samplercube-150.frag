// GL_ARB_texture_gather's textureGather(samplerCube, vec3). ARB_texture_gather
// mesa: accept
#version 150
#extension GL_ARB_texture_gather : require
out vec4 c;
uniform samplerCube s;
void main() {
    c = textureGather(s, vec3(0.0, 0.0, 1.0));
}
