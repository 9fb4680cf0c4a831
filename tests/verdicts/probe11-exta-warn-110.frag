// GL_EXT_texture_array enabled with `warn`. GLSL 1.10 §3.3
// mesa: accept
#version 110
#extension GL_EXT_texture_array : warn
uniform sampler2DArray s;
uniform vec3 q;
void main() { gl_FragColor = texture2DArray(s, q); }
