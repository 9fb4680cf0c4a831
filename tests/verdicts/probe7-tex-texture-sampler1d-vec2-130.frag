// texture(sampler1D, vec2): the coordinate is float. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(17): error: no matching function for call to `texture(sampler1D, vec2)'; candidates are:
#version 130
uniform sampler1D s;
void main() {
    gl_FragColor = texture(s, vec2(0.5));
}
