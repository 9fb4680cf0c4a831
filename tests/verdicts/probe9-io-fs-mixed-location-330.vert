// One output with layout(location), one without (GLSL 3.30 §4.4.2: error when more than one output and any lacks location? Mesa).
// mesa: accept
#version 330
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
