// textureGather on samplerCubeArray with GL_ARB_texture_gather in 1.30. ARB_texture_gather, ARB_texture_cube_map_array
// mesa: accept
#version 130
#extension GL_ARB_texture_cube_map_array : require
#extension GL_ARB_texture_gather : require
uniform samplerCubeArray s;
in vec4 q;
out vec4 c;
void main() { c = textureGather(s, q); }
