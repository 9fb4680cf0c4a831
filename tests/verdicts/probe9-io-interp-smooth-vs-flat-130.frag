// vec4 varying: `smooth` in the vertex shader, `flat` in the fragment shader (interpolation qualifiers must match before 4.30).
// mesa: reject: error: vertex shader output `v' specifies smooth interpolation qualifier, but fragment shader input specifies flat interpolation qualifier
#version 130
flat in vec4 v;
void main() {
    gl_FragColor = v;
}
