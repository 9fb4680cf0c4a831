// gl_FrontColor written from the swizzle gl_Color.bgra; the fragment shader reads gl_Color. GLSL 1.50 §7.3 "Vertex Shader Built-In Attributes"
// mesa: accept
#version 150 compatibility
void main() {
    gl_Position = ftransform();
    gl_FrontColor = gl_Color.bgra;
}
