// sampler2DArray is not a type in 1.20 without GL_EXT_texture_array. GLSL 1.20 §4.1.7 "Samplers"
// mesa: reject: 0:4(24): error: syntax error, unexpected NEW_IDENTIFIER, expecting '{'
#version 120
uniform sampler2DArray s;
void main() {
    gl_FragColor = texture2DArray(s, vec3(0.5));
}
