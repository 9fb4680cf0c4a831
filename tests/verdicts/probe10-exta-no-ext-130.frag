// texture2DArray in 1.30 without the extension. EXT_texture_array
// mesa: reject: 0:5(30): error: no function with name 'texture2DArray'
#version 130
uniform sampler2DArray s;
void main() { gl_FragColor = texture2DArray(s, vec3(0.5, 0.5, 1.0)); }
