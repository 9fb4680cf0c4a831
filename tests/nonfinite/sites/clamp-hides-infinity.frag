// site: Normal.y / w
#version 330 core
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    float w = Normal.x - Normal.x;
    FragColor = vec4(clamp(vec3(Normal.y / w), 0.0, 1.0), 1.0);
}
