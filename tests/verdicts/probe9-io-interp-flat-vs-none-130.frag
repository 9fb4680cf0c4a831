// vec4 varying: `flat` in the vertex shader, `no qualifier` in the fragment shader (GLSL ≤4.30 §4.3.9/§4.5: interpolation qualifiers must match).
// mesa: reject: error: vertex shader output `v' specifies flat interpolation qualifier, but fragment shader input specifies no interpolation qualifier
#version 130
in vec4 v;
void main() {
    gl_FragColor = v;
}
