// gl_FragColor is deprecated in 1.30 and removed from the core profile in 1.40. GLSL 1.40 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 140
void main() {
    gl_FragColor = vec4(gl_FragCoord.z);
}
