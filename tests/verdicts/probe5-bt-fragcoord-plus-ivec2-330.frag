// gl_FragCoord.xy + ivec2(1): ivec2 converts to vec2 implicitly. GLSL 3.30 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 330
out vec4 c;
void main() {
    vec2 p = gl_FragCoord.xy + ivec2(1);
    c = vec4(p, 0.0, 1.0);
}
