// There is no isampler2DShadow type (shadow samplers are float only). GLSL 1.30 §4.1.7 "Samplers"
// mesa: reject: 0:4(26): error: syntax error, unexpected NEW_IDENTIFIER, expecting '{'
#version 130
uniform isampler2DShadow s;
void main() {
    gl_FragColor = vec4(1.0);
}
