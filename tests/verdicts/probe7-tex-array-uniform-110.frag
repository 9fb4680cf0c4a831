// A uniform array of samplers indexed with constants. GLSL 1.10 §4.1.7 "Samplers"
// mesa: accept
#version 110
uniform sampler2D s[2];
void main() {
    gl_FragColor = texture2D(s[0], vec2(0.5)) + texture2D(s[1], vec2(0.5));
}
