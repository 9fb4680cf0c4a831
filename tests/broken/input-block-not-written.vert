#version 330 core
in vec4 VertexPosition;
out VertexData {
    vec4 color;
} outputs;
void main() { outputs.color = vec4(1); gl_Position = VertexPosition; }
