// sampler1DArray with texture(sampler1DArray, vec2). GLSL 1.30 §4.1.7 "Samplers"
// mesa: accept
#version 130
uniform sampler1DArray s;
void main() {
    gl_FragColor = texture(s, vec2(0.5, 0.0));
}
