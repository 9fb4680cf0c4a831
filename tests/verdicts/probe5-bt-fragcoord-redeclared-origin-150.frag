// gl_FragCoord redeclared with origin_upper_left, then used in arithmetic. GLSL 1.50 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 150
out vec4 c;
layout(origin_upper_left) in vec4 gl_FragCoord;
void main() {
    vec2 p = gl_FragCoord.xy * 0.5;
    c = vec4(p, gl_FragCoord.zw);
}
