// A constant index past the end of a sampler array. GLSL 1.30 §5.7 "Structure and Array Operations"
// mesa: reject: 0:6(25): error: array index must be < 2
#version 130
uniform sampler2D s[2];
void main() {
    gl_FragColor = texture(s[2], vec2(0.5));
}
