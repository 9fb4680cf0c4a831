// vec4 varying: `no qualifier` in the vertex shader, `flat` in the fragment shader (interpolation qualifiers must match before 4.30).
// mesa: reject: error: vertex shader output `v' specifies no interpolation qualifier, but fragment shader input specifies flat interpolation qualifier
#version 130
out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
