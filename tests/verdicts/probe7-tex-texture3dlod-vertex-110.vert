// texture3DLod in a vertex shader. GLSL 1.10 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 110
uniform sampler3D s;
void main() {
    gl_Position = texture3DLod(s, vec3(0.5), 0.0);
}
