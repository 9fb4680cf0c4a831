// gl_FragData[1] = vec4(gl_PointCoord, 0.0, 1.0). GLSL 1.20 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 120
void main() {
    gl_FragData[0] = vec4(1.0);
    gl_FragData[1] = vec4(gl_PointCoord, 0.0, 1.0);
}
