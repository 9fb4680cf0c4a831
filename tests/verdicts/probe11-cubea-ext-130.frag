// samplerCubeArray with texture and textureLod in 1.30 via GL_ARB_texture_cube_map_array. ARB_texture_cube_map_array
// mesa: accept
#version 130
#extension GL_ARB_texture_cube_map_array : require
uniform samplerCubeArray s;
in vec4 q;
out vec4 c;
void main() { c = texture(s, q) + textureLod(s, q, 1.0) + vec4(textureSize(s, 0), 1.0); }
