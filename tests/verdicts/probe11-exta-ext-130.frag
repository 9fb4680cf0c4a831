// texture2DArray in 1.30 with GL_EXT_texture_array enabled. EXT_texture_array
// mesa: accept
#version 130
#extension GL_EXT_texture_array : enable
uniform sampler2DArray s;
in vec3 q;
out vec4 c;
void main() { c = texture2DArray(s, q) + texture(s, q); }
