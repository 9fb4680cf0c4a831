// shadow2DLod in a vertex shader. GLSL 1.20 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 120
uniform sampler2DShadow s;
void main() {
    gl_Position = shadow2DLod(s, vec3(0.5), 0.0);
}
