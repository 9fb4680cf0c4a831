// texture, textureProj and textureGrad on isampler2DRect. GLSL 1.40 §8.7
// mesa: accept
#version 140
uniform isampler2DRect s;
in vec4 q;
out vec4 c;
void main() { c = vec4(texture(s, q.xy) + textureProj(s, q) + textureProjOffset(s, q.xyz, ivec2(1)) + textureGrad(s, q.xy, vec2(1.0), vec2(1.0))); }
