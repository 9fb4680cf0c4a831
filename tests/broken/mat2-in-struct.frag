#version 330 core
// expect-error: 5:10 not supported
struct Transform2D {
    vec2 offset;
    mat2 rotation;
};
uniform Transform2D t;
out vec4 FragColor;
void main() { FragColor = vec4(t.rotation * t.offset, 0.0, 1.0); }
