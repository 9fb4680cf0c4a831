// A user `float sin(float)` in 1.20, then `sin(vec2)`: Mesa hides every built-in overload of a name once a shader declares one (GLSL 1.20 §6.1 "Function Definitions")
// mesa: reject: 0:5(24): error: no matching function for call to `sin(vec2)'; candidates are:
#version 120
float sin(float x) { return x * 0.5; }
void main() { vec2 v = sin(vec2(0.5)); gl_FragColor = vec4(v, sin(1.0), 1.0); }
