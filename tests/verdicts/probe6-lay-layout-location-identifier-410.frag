// `location` is not a keyword: a variable may be named so. GLSL 4.10 §3.6
// mesa: accept
#version 410
out vec4 color;
void main() { float location = 1.0; color = vec4(location); }
