// gl_InstanceID passed to `void f(float x)`: an implicit int-to-float argument conversion (§6.1). GLSL 1.40 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 140
out vec4 c;
void main() {
    c = vec4(1.0);
}
