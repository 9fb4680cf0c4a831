// A flat uvec2 varying (GLSL 1.30 §4.3.4/§4.3.6: integer fragment inputs must be flat).
// mesa: accept
#version 130
flat in uvec2 v;
void main() {
    gl_FragColor = vec4(vec2(v), 0.0, 1.0);
}
