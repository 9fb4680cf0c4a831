// A flat uvec4 varying (GLSL 1.30 §4.3.4/§4.3.6: integer fragment inputs must be flat).
// mesa: accept
#version 130
flat in uvec4 v;
void main() {
    gl_FragColor = vec4(v);
}
