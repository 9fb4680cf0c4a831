// gl_FragData[gl_MaxDrawBuffers - 1]: a constant index. GLSL 1.20 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 120
void main() {
    gl_FragData[gl_MaxDrawBuffers - 1] = vec4(1.0);
}
