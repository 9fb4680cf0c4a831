// gl_FragCoord redeclared with origin_upper_left, linked with a vertex shader that only writes gl_Position: a built-in input, not a varying. GLSL 1.50 §4.3.8.1 "Input Layout Qualifiers"
// mesa: accept
#version 150
void main() {
    gl_Position = vec4(0.0);
}
