// texture without bias in a vertex shader. GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 150
out vec4 c;
void main() {
    c = vec4(1.0);
}
