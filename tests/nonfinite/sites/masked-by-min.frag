// site: w / w
#version 330 core
in vec3 Normal;
in vec4 Position;
out vec4 FragColor;
void main() {
    // 0/0 is a NaN, which min() hides on drivers that return the other operand.
    float w = Normal.x - Normal.x;
    FragColor = vec4(min(vec3(w / w), vec3(1.0)), 1.0);
}
