// site: 1.0 / w
#version 330 core
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    float w = Normal.x - Normal.x;
    FragColor = vec4(vec3(1.0 / w), 1.0);
}
