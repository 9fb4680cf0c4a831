// A sampler parameter passed on to another function. GLSL 1.30 §4.1.7 "Samplers"
// mesa: accept
#version 130
uniform sampler2D s;
vec4 inner(sampler2D t) { return texture(t, vec2(0.5)); }
vec4 outer(sampler2D t) { return inner(t) * 2.0; }
void main() {
    gl_FragColor = outer(s);
}
