// gl_FrontFacing as a ?: condition. GLSL 1.20 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 120
void main() {
    float s = gl_FrontFacing ? 1.0 : -1.0;
    gl_FragColor = vec4(s);
}
