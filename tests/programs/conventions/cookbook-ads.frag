// Cookbook family: the colour computed per vertex.
#version 400
in vec3 LightIntensity;
layout (location = 0) out vec4 FragColor;
void main() {
    FragColor = vec4(LightIntensity, 1.0);
}
