// The fragment stage of the vertex-site programs: the normal as a colour.
#version 330 core
in vec3 Normal;
out vec4 FragColor;
void main() {
    FragColor = vec4(abs(Normal), 1.0);
}
