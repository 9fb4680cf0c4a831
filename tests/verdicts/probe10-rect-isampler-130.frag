// isampler2DRect before 1.40. GLSL 1.40 §4.1.7
// mesa: reject: 0:4(24): error: syntax error, unexpected NEW_IDENTIFIER, expecting '{'
#version 130
uniform isampler2DRect s;
out vec4 c;
void main() { c = vec4(texelFetch(s, ivec2(1))); }
