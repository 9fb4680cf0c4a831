// a function-like macro that expands to lookups on several sampler kinds. GLSL 4.00 §3.3
// mesa: accept
#version 400
#define GATHER(t, p, k) textureGather(t, p, k)
#define PICK(arr, i) arr[(i) % 2]
uniform sampler2DRect r[2];
uniform samplerCubeArray ca;
uniform int k;
in vec4 q;
out vec4 c;
void main() { c = GATHER(PICK(r, k), q.xy, 1) + GATHER(ca, q, 0); }
