// GL_EXT_texture_array and GL_ARB_texture_rectangle lookups together in GLSL 1.10. EXT_texture_array, ARB_texture_rectangle
// mesa: accept
#version 110
#extension GL_EXT_texture_array : enable
#extension GL_ARB_texture_rectangle : enable
uniform sampler2DArray a;
uniform sampler2DRect r;
uniform sampler1DArrayShadow sh;
uniform vec3 q;
void main() { gl_FragColor = texture2DArray(a, vec3(texture2DRect(r, q.xy).xy, 0.0)) + shadow1DArray(sh, q); }
