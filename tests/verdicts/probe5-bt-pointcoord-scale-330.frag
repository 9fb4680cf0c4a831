// gl_PointCoord (a vec2, GLSL 1.20) in vec2 arithmetic. GLSL 3.30 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 330
out vec4 c;
void main() {
    vec2 p = gl_PointCoord * 2.0 - 1.0;
    c = vec4(p, 0.0, 1.0);
}
