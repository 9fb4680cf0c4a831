// gl_FrontFacing is read-only: assigning to it is an error. GLSL 1.30 §7.2 "Fragment Shader Special Variables"
// mesa: reject: 0:5(2): error: assignment to read-only variable 'gl_FrontFacing'
#version 130
void main() {
    gl_FrontFacing = false;
    gl_FragColor = vec4(1.0);
}
