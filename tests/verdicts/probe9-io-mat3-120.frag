// A mat3 varying (GLSL §4.3.4/§4.3.6: matrices may be varyings/outputs).
// mesa: accept
#version 120
varying mat3 v;
void main() {
    gl_FragColor = vec4(v[0], 1.0);
}
