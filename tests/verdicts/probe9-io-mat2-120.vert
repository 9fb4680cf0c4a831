// A mat2 varying (GLSL §4.3.4/§4.3.6: matrices may be varyings/outputs).
// mesa: accept
#version 120
varying mat2 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = mat2(1.0);
}
