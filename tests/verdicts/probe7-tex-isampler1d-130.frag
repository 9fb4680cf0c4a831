// isampler1D with texture(isampler1D, float) returns ivec4. GLSL 1.30 §4.1.7 "Samplers"
// mesa: accept
#version 130
uniform isampler1D s;
void main() {
    ivec4 r = texture(s, 0.5);
    gl_FragColor = vec4(r);
}
