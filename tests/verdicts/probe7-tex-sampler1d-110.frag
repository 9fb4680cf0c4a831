// sampler1D with texture1D. GLSL 1.10 §4.1.7 "Samplers"
// mesa: accept
#version 110
uniform sampler1D s;
void main() {
    gl_FragColor = texture1D(s, 0.5);
}
