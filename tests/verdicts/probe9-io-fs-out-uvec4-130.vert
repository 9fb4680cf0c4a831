// An unsigned fragment output `out uvec4` (GLSL 1.30 §4.3.4).
// mesa: accept
#version 130
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
