// samplerCubeArray after GL_ARB_texture_cube_map_array is disabled. GLSL 1.30 §3.3
// mesa: reject: 0:5(26): error: syntax error, unexpected NEW_IDENTIFIER, expecting '{'
#version 130
#extension GL_ARB_texture_cube_map_array : disable
uniform samplerCubeArray s;
in vec4 q;
out vec4 c;
void main() { c = texture(s, q); }
