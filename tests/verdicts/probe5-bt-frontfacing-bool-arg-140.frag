// gl_FrontFacing passed to `float f(bool b)`. GLSL 1.40 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 140
out vec4 c;
float f(bool b) { return b ? 1.0 : 0.0; }
void main() {
    c = vec4(f(gl_FrontFacing));
}
