// gl_FragData[1] passed to an `out vec4` parameter. GLSL 1.20 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 120
void g(out vec4 p) { p = vec4(0.5); }
void main() {
    gl_FragData[0] = vec4(1.0);
    g(gl_FragData[1]);
}
