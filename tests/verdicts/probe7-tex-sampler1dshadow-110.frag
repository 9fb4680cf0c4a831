// sampler1DShadow with shadow1D (vec3 coordinate: s, unused, reference). GLSL 1.10 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 110
uniform sampler1DShadow s;
void main() {
    gl_FragColor = shadow1D(s, vec3(0.5));
}
