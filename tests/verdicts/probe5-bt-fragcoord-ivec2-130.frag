// ivec2(gl_FragCoord.xy): a vec2-to-ivec2 constructor. GLSL 1.30 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 130
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    gl_FragColor = vec4(vec2(p), 0.0, 1.0);
}
