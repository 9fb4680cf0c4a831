// gl_FragCoord redeclared without a layout qualifier, linked with a vertex shader: a built-in input, not a varying. GLSL 3.30 §4.3.8.1 "Input Layout Qualifiers"
// mesa: accept
#version 330
void main() {
    gl_Position = vec4(0.0);
}
