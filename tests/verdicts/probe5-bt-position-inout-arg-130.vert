// gl_Position passed to an `inout vec4` parameter. GLSL 1.30 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 130
void h(inout vec4 p) { p.x += 1.0; }
void main() {
    gl_Position = vec4(0.0);
    h(gl_Position);
}
