// packUnorm2x16 and unpackUnorm2x16 in 4.00. GLSL 4.00 §8.4
// mesa: accept
#version 400
uniform vec2 v;
out vec4 c;
void main() { c = unpackUnorm2x16(packUnorm2x16(v)).xyxy; }
