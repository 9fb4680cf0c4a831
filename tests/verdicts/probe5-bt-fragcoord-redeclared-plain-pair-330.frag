// gl_FragCoord redeclared without a layout qualifier, linked with a vertex shader: a built-in input, not a varying. GLSL 3.30 §4.3.8.1 "Input Layout Qualifiers"
// mesa: accept
#version 330
in vec4 gl_FragCoord;
out vec4 c;
void main() {
    c = vec4(gl_FragCoord.z);
}
