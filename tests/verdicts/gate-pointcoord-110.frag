// gl_PointCoord arrives in GLSL 1.20. GLSL 1.20 §7.2 "Fragment Shader Special Variables"
// mesa: reject: 0:5(22): error: `gl_PointCoord' undeclared
#version 110
void main() {
    gl_FragColor = vec4(gl_PointCoord, 0.0, 1.0);
}
