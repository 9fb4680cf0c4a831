// Per-vertex lighting: the fragment shader only passes the colour on.
#version 330 core
in vec4 Color;
out vec4 FragColor;
void main() {
    FragColor = Color;
}
