// texture2D with an ivec2 coordinate: 1.20 converts ivec2 to vec2. GLSL 1.20 §4.1.10 "Implicit Conversions"
// mesa: accept
#version 120
uniform sampler2D s;
void main() {
    gl_FragColor = texture2D(s, ivec2(0, 1));
}
