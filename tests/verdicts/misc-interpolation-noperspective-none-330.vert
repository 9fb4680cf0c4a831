// Interpolation qualifiers of a varying in the two stages: vertex `noperspective`, fragment `none` (before 4.40 Mesa
// compares them as written). GLSL 3.30 §4.3.9 "Interpolation"
// mesa: reject: error: vertex shader output `c' specifies noperspective interpolation qualifier, but fragment shader input specifies no interpolation qualifier
#version 330 core
noperspective out vec3 c;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    c = vec3(1.0);
}
