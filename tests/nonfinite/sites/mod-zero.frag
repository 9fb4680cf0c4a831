// site: mod(Normal.x, Normal.y - Normal.y)
#version 330 core
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    FragColor = vec4(vec3(mod(Normal.x, Normal.y - Normal.y)), 1.0);
}
