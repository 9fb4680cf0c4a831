// shadow2DArray returns a vec4. EXT_texture_array
// mesa: accept
#version 110
#extension GL_EXT_texture_array : enable
uniform sampler2DArrayShadow s;
uniform vec4 q;
void main() { float d = shadow2DArray(s, q).x; gl_FragColor = vec4(d) + shadow2DArray(s, q); }
