// an array of sampler1DArrayShadow indexed in a loop with GL_EXT_texture_array. EXT_texture_array, GLSL 1.10 §4.1.7
// mesa: accept
#version 110
#extension GL_EXT_texture_array : enable
uniform sampler1DArrayShadow s[2];
uniform vec3 q;
void main() { vec4 a = vec4(0.0); for (int i = 0; i < 2; i++) a += shadow1DArray(s[i], q); gl_FragColor = a; }
