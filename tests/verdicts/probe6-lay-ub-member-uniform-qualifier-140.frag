// A uniform block member may repeat the `uniform` qualifier. GLSL 1.40 §4.3.5
// mesa: accept
#version 140
uniform B { uniform vec4 a; };
out vec4 color;
void main() { color = a; }
