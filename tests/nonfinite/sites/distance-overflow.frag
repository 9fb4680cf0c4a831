// site: distance(Position.xyz * 1e30, vec3(0.0))
#version 330 core
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    FragColor = vec4(vec3(distance(Position.xyz * 1e30, vec3(0.0)) * 1e-30), 1.0);
}
