// texture2D with an int bias: 1.20 converts it to float. GLSL 1.20 §4.1.10 "Implicit Conversions"
// mesa: accept
#version 120
uniform sampler2D s;
void main() {
    gl_FragColor = texture2D(s, vec2(0.5), 1);
}
