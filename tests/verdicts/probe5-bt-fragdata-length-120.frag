// gl_FragData.length() is gl_MaxDrawBuffers. GLSL 1.20 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 120
void main() {
    int n = gl_FragData.length();
    gl_FragData[0] = vec4(float(n - gl_MaxDrawBuffers));
}
