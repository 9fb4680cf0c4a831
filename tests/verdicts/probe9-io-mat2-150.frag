// A mat2 varying (GLSL §4.3.4/§4.3.6: matrices may be varyings/outputs).
// mesa: accept
#version 150
in mat2 v;
out vec4 fragColor;
void main() {
    fragColor = vec4(v[0], v[1]);
}
