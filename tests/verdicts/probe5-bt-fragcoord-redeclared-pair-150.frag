// gl_FragCoord redeclared with origin_upper_left, linked with a vertex shader that only writes gl_Position: a built-in input, not a varying. GLSL 1.50 §4.3.8.1 "Input Layout Qualifiers"
// mesa: accept
#version 150
layout(origin_upper_left) in vec4 gl_FragCoord;
out vec4 c;
void main() {
    c = vec4(gl_FragCoord.xy * 0.5, gl_FragCoord.zw);
}
