// shadow1DProj(sampler1DShadow, vec4, float bias). GLSL 1.20 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 120
uniform sampler1DShadow s;
void main() {
    gl_FragColor = shadow1DProj(s, vec4(0.5, 0.0, 0.5, 1.0), 0.5);
}
