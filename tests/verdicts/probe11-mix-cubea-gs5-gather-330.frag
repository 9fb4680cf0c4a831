// textureGather on samplerCubeArray(Shadow) in 3.30 with GL_ARB_texture_cube_map_array and GL_ARB_gpu_shader5. ARB_texture_cube_map_array, ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
#extension GL_ARB_texture_cube_map_array : require
uniform samplerCubeArray s;
uniform samplerCubeArrayShadow t;
in vec4 q;
out vec4 c;
void main() { c = textureGather(s, q, 2) + textureGather(t, q, 0.5); }
