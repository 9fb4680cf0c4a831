// gl_ClipVertex is a vertex output of GLSL 1.10 (user clip planes, all disabled by default)
// mesa: accept
void main() {
    gl_ClipVertex = gl_ModelViewMatrix * gl_Vertex;
    gl_Position = ftransform();
}
