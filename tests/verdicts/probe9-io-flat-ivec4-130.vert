// A flat ivec4 varying (GLSL 1.30 §4.3.4/§4.3.6: integer fragment inputs must be flat).
// mesa: accept
#version 130
flat out ivec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = ivec4(1);
}
