// A sampler-array parameter indexed with a dynamically uniform int in 4.00. GLSL 4.00 §4.1.7 "Samplers"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2D s[2];
uniform int i;
vec4 look(sampler2D t[2], int k) { return texture(t[k], vec2(0.5)); }
void main() {
    c = look(s, i);
}
