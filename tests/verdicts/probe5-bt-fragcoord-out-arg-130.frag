// gl_FragCoord is read-only: passing it to an `out vec4` parameter is an error. GLSL 1.30 §7.2 "Fragment Shader Special Variables"
// mesa: reject: 0:6(4): error: function parameter 'out p' references the read-only variable 'gl_FragCoord'
#version 130
void g(out vec4 p) { p = vec4(0.0); }
void main() {
    g(gl_FragCoord);
    gl_FragColor = vec4(1.0);
}
