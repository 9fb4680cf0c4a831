// gl_InstanceID is read-only: passing it to an `out int` parameter is an error. GLSL 1.40 §7.1 "Vertex Shader Special Variables"
// mesa: reject: 0:6(4): error: function parameter 'out x' references the read-only variable 'gl_InstanceID'
#version 140
void g(out int x) { x = 1; }
void main() {
    g(gl_InstanceID);
    gl_Position = vec4(0.0);
}
