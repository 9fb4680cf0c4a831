// an array of sampler2DRect indexed by a uniform in 4.00, with textureSize. GLSL 4.00 §4.1.7
// mesa: accept
#version 400
uniform sampler2DRect s[3];
uniform int i;
out vec4 c;
void main() { c = texture(s[i], vec2(textureSize(s[2 - i]))) + textureGather(s[i], vec2(1.0), 1); }
