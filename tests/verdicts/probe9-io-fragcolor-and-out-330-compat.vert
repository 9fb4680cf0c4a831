// gl_FragColor written together with a user `out vec4` (GLSL 1.30 §7.2: error to write both).
// mesa: reject: 0:0(0): error: fragment shader writes to both `gl_FragColor' and `o'
#version 330 compatibility
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
