// The length() method of a sampler array. GLSL 3.30 §4.1.9 "Arrays"
// mesa: accept
#version 330
out vec4 c;
uniform sampler2D s[3];
void main() {
    c = texture(s[2], vec2(0.5)) * float(s.length());
}
