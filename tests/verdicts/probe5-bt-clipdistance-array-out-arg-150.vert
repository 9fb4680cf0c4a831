// the whole redeclared gl_ClipDistance[2] passed to an `out float[2]` parameter. GLSL 1.50 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 150
out float gl_ClipDistance[2];
void g(out float x[2]) { x[0] = 1.0; x[1] = -1.0; }
void main() {
    gl_Position = vec4(0.0);
    g(gl_ClipDistance);
}
