// Interpolation qualifiers of a varying in the two stages: vertex `smooth`, fragment `none` (before 4.40 Mesa
// compares them as written). GLSL 3.30 §4.3.9 "Interpolation"
// mesa: reject: error: vertex shader output `c' specifies smooth interpolation qualifier, but fragment shader input specifies no interpolation qualifier
#version 330 core
out vec4 FragColor;
 in vec3 c;
void main() {
    FragColor = vec4(c, 1.0);
}
