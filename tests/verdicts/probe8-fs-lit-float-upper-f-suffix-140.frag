// The float suffix `0.5F` (GLSL 1.40 §4.1.4 "Floats")
// mesa: accept
#version 140
out vec4 c;
void main() { float k = 0.5F; c = vec4(k); }
