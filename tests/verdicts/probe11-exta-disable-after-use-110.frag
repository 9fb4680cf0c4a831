// GL_EXT_texture_array disabled after a sampler2DArray uniform is declared. GLSL 1.10 §3.3
// mesa: reject: 0:6(1): error: #extension directive is not allowed in the middle of a shader
#version 110
#extension GL_EXT_texture_array : enable
uniform sampler2DArray s;
#extension GL_EXT_texture_array : disable
uniform vec3 q;
void main() { gl_FragColor = texture2DArray(s, q); }
