// A sampler as the right operand of the comma operator. GLSL 3.30 §4.1.7 "Samplers"
// mesa: accept
#version 330
out vec4 c;
uniform sampler2D a;
uniform float x;
void main() {
    c = texture((x, a), vec2(0.5));
}
