// Interpolation qualifiers of a varying in the two stages: vertex `flat`, fragment `flat` (before 4.40 Mesa
// compares them as written). GLSL 3.30 §4.3.9 "Interpolation"
// mesa: accept
#version 330 core
out vec4 FragColor;
flat in vec3 c;
void main() {
    FragColor = vec4(c, 1.0);
}
