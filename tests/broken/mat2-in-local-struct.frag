#version 330 core
// expect-error: 7:14 of a struct declared in a function is not supported
out vec4 FragColor;
void main() {
    struct Transform2D {
        vec2 offset;
        mat2 rotation;
    } t = Transform2D(vec2(1.0), mat2(1.0));
    FragColor = vec4(t.rotation * t.offset, 0.0, 1.0);
}
