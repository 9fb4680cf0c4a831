// gl_ClipDistance not redeclared: sized by its largest constant index. GLSL 1.30 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 130
void main() {
    gl_FragColor = vec4(1.0);
}
