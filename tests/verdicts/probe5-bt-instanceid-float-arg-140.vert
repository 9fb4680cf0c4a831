// gl_InstanceID passed to `void f(float x)`: an implicit int-to-float argument conversion (§6.1). GLSL 1.40 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 140
float f(float x) { return x * 2.0; }
void main() {
    gl_Position = vec4(f(gl_InstanceID));
}
