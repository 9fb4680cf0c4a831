// sampler2DArray and sampler1DArrayShadow parameters in GLSL 1.20. EXT_texture_array
// mesa: accept
#version 120
#extension GL_EXT_texture_array : enable
uniform sampler2DArray s;
uniform sampler1DArrayShadow t;
uniform vec3 q;
vec4 look(sampler2DArray a, sampler1DArrayShadow b, vec3 p) { return texture2DArray(a, p) * shadow1DArray(b, p); }
void main() { gl_FragColor = look(s, t, q); }
