// `goto`: a reserved keyword (GLSL §3.6 "Keywords")
// mesa: reject: 0:5(30): error: illegal use of reserved word `goto'
#version 150
out vec4 c;
void main() { float s = 0.5; goto end; s = 0.25; end: c = vec4(s); }
