// samplerCubeShadow arrives in 1.30 (it is not a 1.20 keyword). GLSL 1.30 §4.1.7 "Samplers"
// mesa: reject: 0:4(27): error: syntax error, unexpected NEW_IDENTIFIER, expecting '{'
#version 120
uniform samplerCubeShadow s;
void main() {
    gl_FragColor = vec4(1.0);
}
