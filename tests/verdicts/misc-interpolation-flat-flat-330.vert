// Interpolation qualifiers of a varying in the two stages: vertex `flat`, fragment `flat` (before 4.40 Mesa
// compares them as written). GLSL 3.30 §4.3.9 "Interpolation"
// mesa: accept
#version 330 core
flat out vec3 c;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    c = vec3(1.0);
}
