// an array of sampler2DArray indexed by a uniform in GLSL 1.20. EXT_texture_array, GLSL 1.20 §4.1.7
// mesa: accept
#version 120
#extension GL_EXT_texture_array : enable
uniform sampler2DArray s[3];
uniform int i;
uniform vec3 q;
void main() { gl_FragColor = texture2DArray(s[i], q) + texture2DArray(s[int(q.z) + 1], q); }
