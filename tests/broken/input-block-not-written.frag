#version 330 core
// expect-error: 4:4 not written by the vertex shader
// the vertex shader names its block VertexData
in FragmentData {
    vec4 color;
} inputs;
out vec4 FragColor;
void main() { FragColor = inputs.color; }
