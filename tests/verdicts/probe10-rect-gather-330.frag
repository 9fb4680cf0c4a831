// textureGather on a rectangle sampler needs 4.00. GLSL 4.00 §8.9.3
// mesa: reject: 0:6(19): error: no function with name 'textureGather'
#version 330
uniform sampler2DRect s;
out vec4 c;
void main() { c = textureGather(s, vec2(1.0)); }
