#version 330 core
// expect-error: 5:1 unterminated block comment
out vec4 FragColor;
void main() { FragColor = vec4(1.0); }
/* a comment that never ends
