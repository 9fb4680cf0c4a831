// Fragment outputs at locations 0 and 2. GLSL 4.00 §4.3.8.2
// mesa: accept
#version 400
layout(location = 0) out vec4 color;
layout(location = 2) out vec4 extra;
void main() { color = vec4(1.0); extra = vec4(0.5); }
