// texture2D on a sampler2DShadow: depth comparisons go through shadow2D. GLSL 1.10 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(17): error: no matching function for call to `texture2D(sampler2DShadow, vec2)'; candidates are:
#version 110
uniform sampler2DShadow s;
void main() {
    gl_FragColor = texture2D(s, vec2(0.5));
}
