// bitfieldExtract on a texelFetch of usampler2DRect with GL_ARB_gpu_shader5. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
uniform usampler2DRect s;
out vec4 c;
void main() { uvec4 t = texelFetch(s, ivec2(gl_FragCoord.xy)); c = vec4(bitfieldExtract(t, 0, 4)) + vec4(findMSB(t)); }
