// gl_Position's swizzles: written through .xy, read through .zw and .w. GLSL 1.10 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 110
void main() {
    gl_Position = vec4(1.0);
    gl_Position.xy = vec2(0.5);
    vec2 p = gl_Position.zw * 2.0;
    gl_Position.w = gl_Position.w + p.x;
}
