// Two different uniform blocks with the same binding: allowed. GLSL 4.20 §4.4.5
// mesa: accept
#version 400
#extension GL_ARB_shading_language_420pack : require
layout(binding = 1) uniform A { vec4 a; };
layout(binding = 1) uniform B { vec4 b; };
out vec4 color;
void main() { color = a + b; }
