// An array of samplers passed to a function with a sampler-array parameter. GLSL 1.30 §4.1.7 "Samplers"
// mesa: accept
#version 130
uniform sampler2D s[2];
vec4 look(sampler2D t[2]) { return texture(t[0], vec2(0.5)) + texture(t[1], vec2(0.5)); }
void main() {
    gl_FragColor = look(s);
}
