// A uniform sampler array declared without a size, sized implicitly by its constant indices. GLSL 1.30 §4.1.9 "Arrays"
// mesa: accept
#version 130
uniform sampler2D s[];
void main() {
    gl_FragColor = texture(s[0], vec2(0.5)) + texture(s[1], vec2(0.5));
}
