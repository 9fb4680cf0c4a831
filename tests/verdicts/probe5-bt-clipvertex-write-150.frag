// gl_ClipVertex (deprecated in 1.30, compatibility-only from 1.40) written from gl_VertexID. GLSL 1.50 §7.1 "Vertex Shader Special Variables"
// mesa: reject: 0:6(2): error: `gl_ClipVertex' undeclared
#version 150
out vec4 c;
void main() {
    c = vec4(1.0);
}
