// gl_ClipDistance not redeclared: sized by its largest constant index. GLSL 1.30 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 130
void main() {
    gl_Position = vec4(0.0);
    gl_ClipDistance[0] = 1.0;
    gl_ClipDistance[1] = gl_ClipDistance[0] * 0.5;
}
