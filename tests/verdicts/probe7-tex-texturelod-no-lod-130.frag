// textureLod without its lod argument. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(17): error: no matching function for call to `textureLod(sampler2D, vec2)'; candidates are:
#version 130
uniform sampler2D s;
void main() {
    gl_FragColor = textureLod(s, vec2(0.5));
}
