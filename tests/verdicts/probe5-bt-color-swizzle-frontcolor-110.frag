// gl_FrontColor written from the swizzle gl_Color.bgra; the fragment shader reads gl_Color. GLSL 1.10 §7.3 "Vertex Shader Built-In Attributes"
// mesa: accept
#version 110
void main() {
    gl_FragColor = gl_Color * 0.5;
}
