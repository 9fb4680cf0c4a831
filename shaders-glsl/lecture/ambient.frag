// Ambient shading only: L_a = k_a I_a, the same everywhere.
#version 330 core
uniform vec3 Ambient;   // I_a
in vec4 Color;          // k_a
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    FragColor = vec4(Color.rgb * Ambient, Color.a);
}
