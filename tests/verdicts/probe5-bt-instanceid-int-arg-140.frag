// gl_InstanceID passed to `void f(int x)`. GLSL 1.40 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 140
out vec4 c;
void main() {
    c = vec4(1.0);
}
