// One element of a sampler array passed as a sampler parameter. GLSL 1.30 §4.1.7 "Samplers"
// mesa: accept
#version 130
uniform sampler2D s[2];
vec4 look(sampler2D t) { return texture(t, vec2(0.5)); }
void main() {
    gl_FragColor = look(s[0]) + look(s[1]);
}
