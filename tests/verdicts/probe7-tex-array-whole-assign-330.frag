// A sampler array cannot be assigned (samplers are not l-values). GLSL 3.30 §4.1.7 "Samplers"
// mesa: reject: 0:8(2): error: assignment to read-only variable 's'
#version 330
out vec4 c;
uniform sampler2D s[2];
uniform sampler2D t[2];
void main() {
    s = t;
    c = texture(s[0], vec2(0.5));
}
