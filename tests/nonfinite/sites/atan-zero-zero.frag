// site: atan(Normal.x - Normal.x, 0.0 * Normal.y)
#version 330 core
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    FragColor = vec4(vec3(atan(Normal.x - Normal.x, 0.0 * Normal.y)), 1.0);
}
