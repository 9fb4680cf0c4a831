// A sampler array indexed with a flat input: not dynamically uniform in general, but compilers cannot tell. GLSL 4.00 §4.1.7 "Samplers"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2D s[2];
flat in int i;
void main() {
    c = texture(s[i], vec2(0.5));
}
