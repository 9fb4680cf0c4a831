// textureProjLod in a vertex shader. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 330
uniform sampler2D s;
void main() {
    gl_Position = textureProjLod(s, vec3(0.5, 0.5, 1.0), 0.0);
}
