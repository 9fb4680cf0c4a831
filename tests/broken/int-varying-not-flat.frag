#version 330 core
// expect-error: 3:8 must be declared `flat`
in int MaterialId;
out vec4 FragColor;
void main() { FragColor = vec4(float(MaterialId) / 4.0); }
