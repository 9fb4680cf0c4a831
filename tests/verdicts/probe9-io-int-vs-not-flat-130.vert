// An int vertex output without `flat`, flat fragment input (GLSL: the flat requirement is on fragment inputs; interpolation qualifiers must match in ≤4.20).
// mesa: reject: error: vertex shader output `v' specifies no interpolation qualifier, but fragment shader input specifies flat interpolation qualifier
#version 130
out int v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = 1;
}
