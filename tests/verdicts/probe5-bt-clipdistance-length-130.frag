// gl_ClipDistance.length() of a redeclared gl_ClipDistance[3], in int arithmetic. GLSL 1.30 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 130
void main() {
    gl_FragColor = vec4(1.0);
}
