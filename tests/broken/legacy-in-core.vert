#version 330 core
// expect-error: 4:19 core
void main() {
    gl_Position = gl_ModelViewProjectionMatrix * vec4(0.0, 0.0, 0.0, 1.0);
}
