// From 4.00 sampler arrays may be indexed with dynamically uniform integral expressions. GLSL 400 §4.1.7 "Samplers"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2D s[2];
uniform int i;
void main() {
    c = texture(s[i], vec2(0.5));
}
