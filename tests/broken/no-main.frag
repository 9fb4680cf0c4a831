#version 330 core
// expect-error: 5:1 no `main`
out vec4 FragColor;
void mian() { FragColor = vec4(1.0); }
