// site: length(Normal * 1e-30)
#version 330 core
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    FragColor = vec4(vec3(length(Normal * 1e-30) * 1e30), 1.0);
}
