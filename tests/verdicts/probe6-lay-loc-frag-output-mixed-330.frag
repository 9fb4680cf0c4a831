// One fragment output with a location and one without. GLSL 3.30 §4.3.8.2
// mesa: accept
#version 330
layout(location = 1) out vec4 color;
out vec4 extra;
void main() { color = vec4(1.0); extra = vec4(0.5); }
