// vec4 varying: `noperspective` in the vertex shader, `smooth` in the fragment shader (GLSL ≤4.30 §4.3.9/§4.5: interpolation qualifiers must match).
// mesa: reject: error: vertex shader output `v' specifies noperspective interpolation qualifier, but fragment shader input specifies smooth interpolation qualifier
#version 410
noperspective out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
