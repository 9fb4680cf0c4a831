// A precision qualifier on a sampler uniform (1.30 accepts precision qualifiers, with no effect). GLSL 1.30 §4.5 "Precision and Precision Qualifiers"
// mesa: accept
#version 130
uniform lowp sampler2D s;
void main() {
    gl_FragColor = texture(s, vec2(0.5));
}
