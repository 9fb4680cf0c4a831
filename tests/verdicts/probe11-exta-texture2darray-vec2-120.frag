// texture2DArray takes a vec3. EXT_texture_array
// mesa: reject: 0:6(30): error: no matching function for call to `texture2DArray(sampler2DArray, vec2)'; candidates are:
#version 120
#extension GL_EXT_texture_array : enable
uniform sampler2DArray s;
void main() { gl_FragColor = texture2DArray(s, vec2(0.5)); }
