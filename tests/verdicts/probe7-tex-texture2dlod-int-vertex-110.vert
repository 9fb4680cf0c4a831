// texture2DLod with an int lod: 1.10 has no implicit int-to-float conversion. GLSL 1.10 §4.1.10 "Implicit Conversions"
// mesa: reject: 0:6(16): error: no matching function for call to `texture2DLod(sampler2D, vec2, int)'; candidates are:
#version 110
uniform sampler2D s;
void main() {
    gl_Position = texture2DLod(s, vec2(0.5), 0);
}
