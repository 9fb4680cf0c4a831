// A uniform loop index indexing a sampler array in 4.00 (dynamically uniform). GLSL 4.00 §4.1.7 "Samplers"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2D s[2];
void main() {
    vec4 a = vec4(0.0);
    for (int i = 0; i < 2; i++)
        a += texture(s[i], vec2(0.5));
    c = a;
}
