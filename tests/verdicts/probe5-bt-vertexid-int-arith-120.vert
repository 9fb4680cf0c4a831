// gl_VertexID is GLSL 1.30's (EXT_gpu_shader4 before): not declared in 1.20. GLSL 1.20 §7.1 "Vertex Shader Special Variables"
// mesa: reject: 0:5(10): error: `gl_VertexID' undeclared
#version 120
void main() {
    int k = gl_VertexID * 2 - 1;
    gl_Position = vec4(float(k));
}
