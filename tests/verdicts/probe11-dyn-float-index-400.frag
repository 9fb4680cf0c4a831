// a sampler array index must be an integer. GLSL 4.00 §5.7
// mesa: reject: 0:7(29): error: array index must be integer type
#version 400
uniform sampler2D s[2];
in vec2 q;
out vec4 c;
void main() { c = texture(s[q.x], q); }
