#version 330 core
// expect-error: 5:27 unexpected character
out vec4 FragColor;
void main() {
    FragColor = vec4(1.0) @ 2.0;
}
