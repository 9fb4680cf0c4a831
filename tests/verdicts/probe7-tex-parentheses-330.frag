// A parenthesised sampler is a valid lookup argument. GLSL 3.30 §4.1.7 "Samplers"
// mesa: accept
#version 330
out vec4 c;
uniform sampler2D a;
void main() {
    c = texture((a), vec2(0.5));
}
