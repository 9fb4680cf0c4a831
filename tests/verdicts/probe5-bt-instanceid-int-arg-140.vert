// gl_InstanceID passed to `void f(int x)`. GLSL 1.40 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 140
float f(int x) { return float(x + 1); }
void main() {
    gl_Position = vec4(f(gl_InstanceID));
}
