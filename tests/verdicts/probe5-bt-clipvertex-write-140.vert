// gl_ClipVertex (deprecated in 1.30, compatibility-only from 1.40) written from gl_VertexID. GLSL 1.40 §7.1 "Vertex Shader Special Variables"
// mesa: reject: 0:6(2): error: `gl_ClipVertex' undeclared
#version 140
void main() {
    gl_Position = vec4(0.0);
    gl_ClipVertex = vec4(float(gl_VertexID));
}
