// The float literal `1e40`, beyond the largest float (GLSL 3.30 §4.1.4 "Floats")
// mesa: accept
#version 330
out vec4 c;
void main() { float k = 1e40; c = vec4(k > 1.0 ? 0.5 : 0.25); }
