// site: c /= Normal.x - Normal.x
#version 330 core
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    vec3 c = vec3(1.0);
    c /= Normal.x - Normal.x;
    FragColor = vec4(c, 1.0);
}
