// gl_FrontFacing == true: a bool comparison. GLSL 1.10 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 110
void main() {
    bool b = gl_FrontFacing == true;
    gl_FragColor = vec4(b ? 1.0 : 0.0);
}
