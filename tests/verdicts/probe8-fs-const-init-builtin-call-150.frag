// `const float k = sin(0.5) + abs(-0.25);`: built-in calls with constant arguments initialise a const (GLSL §4.3.3)
// mesa: accept
#version 150
out vec4 c;
const float k = sin(0.5) + abs(-0.25);
void main() { c = vec4(k); }
