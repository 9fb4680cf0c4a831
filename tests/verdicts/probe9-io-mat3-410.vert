// A mat3 varying (GLSL §4.3.4/§4.3.6: matrices may be varyings/outputs).
// mesa: accept
#version 410
out mat3 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = mat3(1.0);
}
