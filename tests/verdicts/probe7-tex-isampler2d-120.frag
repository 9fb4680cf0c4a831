// isampler2D arrives in 1.30 (integer textures). GLSL 1.30 §4.1.7 "Samplers"
// mesa: reject: 0:4(20): error: syntax error, unexpected NEW_IDENTIFIER, expecting '{'
#version 120
uniform isampler2D s;
void main() {
    gl_FragColor = vec4(1.0);
}
