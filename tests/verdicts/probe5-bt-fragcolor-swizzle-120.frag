// gl_FragColor written through .rgb, read back through .r. GLSL 1.20 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 120
void main() {
    gl_FragColor.rgb = vec3(0.5);
    gl_FragColor.a = gl_FragColor.r;
}
