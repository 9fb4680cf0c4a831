// the vertex shader's gl_PerVertex output block redeclared with only gl_Position, which it writes. GLSL 4.10 §7.1 "Built-In Language Variables"
// mesa: accept
#version 410
out vec4 c;
void main() {
    c = vec4(gl_FragCoord.z);
}
