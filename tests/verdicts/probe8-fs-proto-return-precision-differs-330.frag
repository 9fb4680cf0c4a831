// A prototype returning `highp float` and a definition returning `lowp float` (GLSL 1.30 §4.5: precision qualifiers have no semantic meaning on desktop)
// mesa: accept
#version 330
out vec4 c;
highp float f(float x);
lowp float f(float x) { return x * 0.5; }
void main() { c = vec4(f(1.0)); }
