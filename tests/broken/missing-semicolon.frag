#version 330 core
// expect-error: 7:5 expected `,` or `;`
in vec4 Color;
out vec4 FragColor;
void main() {
    vec4 c = Color * 0.5
    FragColor = c;
}
