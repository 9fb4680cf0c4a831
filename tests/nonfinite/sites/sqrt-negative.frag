// site: sqrt(Normal.y)
#version 330 core
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    FragColor = vec4(vec3(sqrt(Normal.y)), 1.0);
}
