// the vertex shader's gl_PerVertex output block redeclared with only gl_Position, which it writes. GLSL 4.10 §7.1 "Built-In Language Variables"
// mesa: accept
#version 410
out gl_PerVertex {
    vec4 gl_Position;
};
void main() {
    gl_Position = vec4(float(gl_VertexID));
}
