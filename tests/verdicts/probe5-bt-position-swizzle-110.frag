// gl_Position's swizzles: written through .xy, read through .zw and .w. GLSL 1.10 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 110
void main() {
    gl_FragColor = vec4(1.0);
}
