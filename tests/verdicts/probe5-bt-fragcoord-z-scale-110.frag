// gl_FragCoord.z (a float) scaled. GLSL 1.10 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 110
void main() {
    float d = gl_FragCoord.z * 0.5;
    gl_FragColor = vec4(d);
}
