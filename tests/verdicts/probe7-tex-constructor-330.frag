// A sampler constructor (there are none). GLSL 3.30 §5.4 "Constructors"
// mesa: reject: 0:7(14): error: cannot construct opaque type `sampler2D'
#version 330
out vec4 c;
uniform sampler2D a;
void main() {
    c = texture(sampler2D(0), vec2(0.5)) + texture(a, vec2(0.5));
}
