// texture2D with an int bias: 1.10 has no implicit conversions. GLSL 1.10 §4.1.10 "Implicit Conversions"
// mesa: reject: 0:6(17): error: no matching function for call to `texture2D(sampler2D, vec2, int)'; candidates are:
#version 110
uniform sampler2D s;
void main() {
    gl_FragColor = texture2D(s, vec2(0.5), 1);
}
