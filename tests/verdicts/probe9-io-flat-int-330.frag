// A flat int varying (GLSL 1.30 §4.3.4/§4.3.6: integer fragment inputs must be flat).
// mesa: accept
#version 330
flat in int v;
out vec4 fragColor;
void main() {
    fragColor = vec4(float(v));
}
