#version 330 core
// expect-error: 4:9 redefined
#define SCALE 2.0
#define SCALE 3.0
out vec4 FragColor;
void main() { FragColor = vec4(SCALE); }
