// gl_FragColor passed to an `inout vec4` parameter. GLSL 3.30 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 330 compatibility
void h(inout vec4 p) { p += vec4(0.25); }
void main() {
    gl_FragColor = vec4(0.0);
    h(gl_FragColor);
}
