// gl_VertexID is a vertex-shader input: not declared in the fragment shader. GLSL 3.30 §7.1 "Vertex Shader Special Variables"
// mesa: reject: 0:6(10): error: `gl_VertexID' undeclared
#version 330
out vec4 c;
void main() {
    int k = gl_VertexID + 1;
    c = vec4(float(k));
}
