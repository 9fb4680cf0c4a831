// An int vertex output without `flat`, flat fragment input (GLSL: the flat requirement is on fragment inputs; interpolation qualifiers must match in ≤4.20).
// mesa: reject: error: vertex shader output `v' specifies no interpolation qualifier, but fragment shader input specifies flat interpolation qualifier
#version 130
flat in int v;
void main() {
    gl_FragColor = vec4(float(v));
}
