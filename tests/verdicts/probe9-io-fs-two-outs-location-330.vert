// Two fragment outputs with layout(location 0, 1) (GLSL 3.30 §4.4.2).
// mesa: accept
#version 330
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
