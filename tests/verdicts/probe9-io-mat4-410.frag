// A mat4 varying (GLSL §4.3.4/§4.3.6: matrices may be varyings/outputs).
// mesa: accept
#version 410
in mat4 v;
out vec4 fragColor;
void main() {
    fragColor = v[0];
}
