// site: inversesqrt(max(Normal.y, 0.0))
#version 330 core
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    FragColor = vec4(vec3(inversesqrt(max(Normal.y, 0.0)) * 0.1), 1.0);
}
