// A sampler as an explicit `in` parameter. GLSL 1.30 §4.1.7 "Samplers"
// mesa: accept
#version 130
uniform sampler2D s;
vec4 look(in sampler2D t) { return texture(t, vec2(0.5)); }
void main() {
    gl_FragColor = look(s);
}
