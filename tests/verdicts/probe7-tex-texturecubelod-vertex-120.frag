// textureCubeLod in a vertex shader. GLSL 1.20 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 120
void main() {
    gl_FragColor = vec4(1.0);
}
