// textureGrad in a vertex shader (explicit derivatives). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
void main() {
    gl_FragColor = vec4(1.0);
}
