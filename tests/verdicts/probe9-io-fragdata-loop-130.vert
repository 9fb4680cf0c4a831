// gl_FragData written in a loop up to gl_MaxDrawBuffers (GLSL §7.2).
// mesa: accept
#version 130
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
