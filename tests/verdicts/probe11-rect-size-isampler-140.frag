// textureSize of isampler2DRect is an ivec2, no level. GLSL 1.40 §8.7
// mesa: accept
#version 140
uniform isampler2DRect s;
out vec4 c;
void main() { ivec2 z = textureSize(s); c = vec4(float(z.x), float(z.y), 0.0, 1.0); }
