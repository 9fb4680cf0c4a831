// `uniform;` with no layout qualifier. GLSL 1.40 §4.3.5.1 (a default declaration needs a layout qualifier)
// mesa: reject: 0:4(8): error: syntax error, unexpected ';'
#version 140
uniform;
uniform B { vec4 a; };
out vec4 color;
void main() { color = a; }
