// gl_PointCoord (a vec2, GLSL 1.20) in vec2 arithmetic. GLSL 1.10 §7.2 "Fragment Shader Special Variables"
// mesa: reject: 0:5(11): error: `gl_PointCoord' undeclared
#version 110
void main() {
    vec2 p = gl_PointCoord * 2.0 - 1.0;
    gl_FragColor = vec4(p, 0.0, 1.0);
}
