// An instanced output block in a 4.10 fragment shader. GLSL 4.10 §4.3.7
// mesa: reject: 0:4(1): error: `out' interface block is not allowed for a fragment shader
#version 410
out O { vec4 color; } o;
void main() { o.color = vec4(1.0); }
