// gl_Color redeclared `smooth in` in the fragment shader; the vertex shader writes gl_FrontColor without redeclaring it. GLSL 1.30 §4.3.7 "Interpolation"
// mesa: reject: error: vertex shader output `gl_FrontColor' specifies no interpolation qualifier, but fragment shader input specifies smooth interpolation qualifier
#version 130
void main() {
    gl_Position = vec4(0.0);
    gl_FrontColor = vec4(0.5);
}
