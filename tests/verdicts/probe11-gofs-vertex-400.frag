// textureGatherOffsets in a vertex shader. GLSL 4.00 §8.9.3
// mesa: accept
#version 400
in vec4 v;
out vec4 c;
void main() { c = v; }
