// texture2DLod in a 1.50 compatibility vertex shader. GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 150 compatibility
void main() {
    gl_FragColor = vec4(1.0);
}
