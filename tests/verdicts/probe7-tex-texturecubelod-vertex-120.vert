// textureCubeLod in a vertex shader. GLSL 1.20 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 120
uniform samplerCube s;
void main() {
    gl_Position = textureCubeLod(s, vec3(0.0, 0.0, 1.0), 1.0);
}
