// A mat4 varying (GLSL §4.3.4/§4.3.6: matrices may be varyings/outputs).
// mesa: accept
#version 120
varying mat4 v;
void main() {
    gl_FragColor = v[0];
}
