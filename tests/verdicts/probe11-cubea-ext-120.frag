// GL_ARB_texture_cube_map_array in GLSL 1.20 (the extension needs 1.30). ARB_texture_cube_map_array
// mesa: accept
#version 120
#extension GL_ARB_texture_cube_map_array : enable
uniform samplerCubeArray s;
void main() { gl_FragColor = vec4(textureSize(s, 0), 1.0); }
