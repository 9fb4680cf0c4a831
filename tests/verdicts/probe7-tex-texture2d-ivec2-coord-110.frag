// texture2D with an ivec2 coordinate in 1.10: no conversion. GLSL 1.10 §4.1.10 "Implicit Conversions"
// mesa: reject: 0:6(17): error: no matching function for call to `texture2D(sampler2D, ivec2)'; candidates are:
#version 110
uniform sampler2D s;
void main() {
    gl_FragColor = texture2D(s, ivec2(0, 1));
}
