// gl_FragData[1] written through .xy. GLSL 1.10 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 110
void main() {
    gl_FragData[0] = vec4(1.0);
    gl_FragData[1] = vec4(0.0);
    gl_FragData[1].xy = vec2(0.5);
}
