// A precision qualifier on a sampler in 1.20 (precision qualifiers arrive in 1.30). GLSL 1.30 §4.5 "Precision and Precision Qualifiers"
// mesa: reject: 0:4(9): error: illegal use of reserved word `lowp'
#version 120
uniform lowp sampler2D s;
void main() {
    gl_FragColor = texture2D(s, vec2(0.5));
}
