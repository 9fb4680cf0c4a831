// A negative constant index into a sampler array. GLSL 3.30 §5.7 "Structure and Array Operations"
// mesa: reject: 0:7(14): error: error index must be >= 0
#version 330
out vec4 c;
uniform sampler2D s[2];
void main() {
    c = texture(s[-1], vec2(0.5));
}
