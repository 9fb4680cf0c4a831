// A sampler array indexed with a constant expression (1 + 0, a const int). GLSL 1.30 §4.1.7 "Samplers"
// mesa: accept
#version 130
uniform sampler2D s[3];
const int k = 2;
void main() {
    gl_FragColor = texture(s[1 + 0], vec2(0.5)) + texture(s[k], vec2(0.5));
}
