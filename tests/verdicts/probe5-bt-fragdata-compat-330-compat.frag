// gl_FragData in the compatibility profile. GLSL 3.30 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 330 compatibility
void main() {
    gl_FragData[0] = vec4(gl_FragCoord.z);
}
