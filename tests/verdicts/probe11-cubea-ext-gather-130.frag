// textureGather on samplerCubeArray in 1.30 without GL_ARB_texture_gather. ARB_texture_cube_map_array
// mesa: reject: 0:8(19): error: no function with name 'textureGather'
#version 130
#extension GL_ARB_texture_cube_map_array : require
uniform samplerCubeArray s;
in vec4 q;
out vec4 c;
void main() { c = textureGather(s, q); }
