// site: normalize(Normal - Normal)
#version 330 core
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    FragColor = vec4(normalize(Normal - Normal), 1.0);
}
