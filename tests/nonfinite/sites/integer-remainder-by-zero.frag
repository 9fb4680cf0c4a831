// site: k % n
#version 330 core
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    int n = int(Normal.x) - int(Normal.x);
    int k = int(gl_FragCoord.x);
    FragColor = vec4(float(k % n) * 0.1, Normal.y, 0.0, 1.0);
}
