// textureProjLod in a vertex shader. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 330
out vec4 c;
void main() {
    c = vec4(1.0);
}
