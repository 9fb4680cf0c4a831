// texture2DLod with an int lod: 1.20 converts int to float implicitly. GLSL 1.20 §4.1.10 "Implicit Conversions"
// mesa: accept
#version 120
uniform sampler2D s;
void main() {
    gl_Position = texture2DLod(s, vec2(0.5), 0);
}
