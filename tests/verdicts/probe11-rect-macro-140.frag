// rectangle lookups written through macros. GLSL 1.40 §3.3
// mesa: accept
#version 140
#define SAMP sampler2DRect
#define LOOK(t, p) textureOffset(t, p, ivec2(1, 1))
uniform SAMP s;
out vec4 c;
void main() { c = LOOK(s, gl_FragCoord.xy); }
