// One output with layout(location), one without (GLSL 3.30 §4.4.2: error when more than one output and any lacks location? Mesa).
// mesa: accept
#version 330
layout(location = 0) out vec4 a;
out vec4 b;
void main() {
    a = vec4(1.0);
    b = vec4(0.5);
}
