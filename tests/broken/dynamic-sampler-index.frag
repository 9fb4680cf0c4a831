#version 330 core
// expect-error: 8:32 constant
uniform sampler2D layers[3];
uniform int layer;
in vec2 uv;
out vec4 FragColor;
void main() {
    FragColor = texture(layers[layer], uv);
}
