// site: exp2(Normal.x * 200.0)
#version 330 core
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    FragColor = vec4(vec3(exp2(Normal.x * 200.0)), 1.0);
}
