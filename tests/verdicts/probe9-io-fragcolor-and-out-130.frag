// gl_FragColor written together with a user `out vec4` (GLSL 1.30 §7.2: error to write both).
// mesa: reject: 0:0(0): error: fragment shader writes to both `gl_FragColor' and `o'
#version 130
out vec4 o;
void main() {
    gl_FragColor = vec4(1.0);
    o = vec4(0.5);
}
