// texture3DLod in a vertex shader. GLSL 1.10 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 110
void main() {
    gl_FragColor = vec4(1.0);
}
