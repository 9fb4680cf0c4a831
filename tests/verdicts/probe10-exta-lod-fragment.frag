// texture2DArrayLod in a fragment shader. EXT_texture_array
// mesa: reject: 0:6(30): error: no function with name 'texture2DArrayLod'
#version 120
#extension GL_EXT_texture_array : enable
uniform sampler2DArray s;
void main() { gl_FragColor = texture2DArrayLod(s, vec3(0.5, 0.5, 1.0), 0.0); }
