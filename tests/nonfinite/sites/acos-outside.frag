// site: acos(Normal.x * 2.0)
#version 330 core
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    FragColor = vec4(vec3(acos(Normal.x * 2.0)), 1.0);
}
