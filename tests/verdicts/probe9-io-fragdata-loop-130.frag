// gl_FragData written in a loop up to gl_MaxDrawBuffers (GLSL §7.2).
// mesa: accept
#version 130
void main() {
    for (int i = 0; i < gl_MaxDrawBuffers; i++) gl_FragData[i] = vec4(1.0);
}
