// texture2DLod in a 1.50 compatibility vertex shader. GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 150 compatibility
uniform sampler2D s;
void main() {
    gl_Position = texture2DLod(s, vec2(0.5), 0.0);
}
