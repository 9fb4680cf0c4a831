// gl_VertexID as a switch selector (§6.2: an integer expression). GLSL 1.30 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 130
void main() {
    float f = 0.0;
    switch (gl_VertexID) {
    case 0: f = 1.0; break;
    default: f = 2.0; break;
    }
    gl_Position = vec4(f);
}
