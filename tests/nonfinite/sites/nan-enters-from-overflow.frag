// entered: sqrt(big)
#version 330 core
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    // `*` overflows to infinity (no site checks it); the infinity then enters sqrt.
    float big = abs(Normal.x) * 1e30 * 1e30 + 1e38;
    FragColor = vec4(vec3(sqrt(big) * 0.0), 1.0);
}
