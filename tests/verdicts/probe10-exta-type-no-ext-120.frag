// sampler2DArray in 1.20 without the extension. GLSL 1.30 §4.1.7
// mesa: reject: 0:4(24): error: syntax error, unexpected NEW_IDENTIFIER, expecting '{'
#version 120
uniform sampler2DArray s;
void main() { gl_FragColor = vec4(1.0); }
