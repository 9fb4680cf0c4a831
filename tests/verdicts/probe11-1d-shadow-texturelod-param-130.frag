// a sampler1DShadow parameter used with textureLod and textureOffset. GLSL 1.30 §6.1
// mesa: accept
#version 130
uniform sampler1DShadow s;
out vec4 c;
float look(sampler1DShadow t, float x) { return textureLod(t, vec3(x, 0.0, 0.5), 0.0) + textureOffset(t, vec3(x, 0.0, 0.5), 1); }
void main() { c = vec4(look(s, 0.25)); }
