// From GLSL 1.40 an unwritten gl_Position is undefined, not an error. GLSL 1.40 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 140
in vec4 p;
out vec4 c;
void main() {
    c = p;
}
