// Before GLSL 1.40 a vertex shader must write gl_Position (Mesa's linker refuses it). GLSL 1.20 §7.1 "Vertex Shader Special Variables"
// mesa: reject: error: vertex shader does not write to `gl_Position'.
#version 120
attribute vec4 p;
varying vec4 c;
void main() {
    c = p;
}
