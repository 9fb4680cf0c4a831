// gl_FragData indexed by a non-constant int. GLSL 1.30 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 130
void main() {
    gl_FragData[int(gl_FragCoord.x) % 2] = vec4(1.0);
}
