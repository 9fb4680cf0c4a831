// max takes (uvec2, ivec2) in 4.00 (int to uint converts one argument). GLSL 4.00 §6.1
// mesa: accept
#version 400
uniform uvec2 u;
uniform ivec2 i;
out vec4 c;
void main() { uvec2 w = max(u, i); uint m = min(3u, i.x); c = vec4(vec2(w), float(m), 1.0); }
