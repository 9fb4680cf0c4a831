// site: log(Normal.z - 0.5)
#version 330 core
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    FragColor = vec4(vec3(log(Normal.z - 0.5)), 1.0);
}
