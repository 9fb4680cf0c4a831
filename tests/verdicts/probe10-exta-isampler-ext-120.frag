// EXT_texture_array adds no integer samplers. EXT_texture_array
// mesa: reject: 0:5(25): error: syntax error, unexpected NEW_IDENTIFIER, expecting '{'
#version 120
#extension GL_EXT_texture_array : enable
uniform isampler2DArray s;
void main() { gl_FragColor = vec4(1.0); }
