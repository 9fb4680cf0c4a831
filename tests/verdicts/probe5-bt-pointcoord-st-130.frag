// gl_PointCoord's .s and .t swizzles. GLSL 1.30 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 130
void main() {
    float s = gl_PointCoord.s + gl_PointCoord.t;
    gl_FragColor = vec4(gl_PointCoord.ts, s, 1.0);
}
