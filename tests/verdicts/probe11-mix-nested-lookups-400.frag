// lookups nested in the coordinates of other lookups across rect, cube-array and 1D-array samplers. GLSL 4.00 §8.9
// mesa: accept
#version 400
uniform sampler2DRect r;
uniform samplerCubeArray ca;
uniform sampler1DArray a;
out vec4 c;
void main() { c = texture(ca, vec4(texture(a, texture(r, vec2(textureSize(r) / 2)).xy).xyz, 1.0)) + textureGather(r, textureLod(ca, vec4(0.5), 0.0).xy * vec2(textureSize(a, 0))); }
