// vec4 varying: `no qualifier` in the vertex shader, `centroid` in the fragment shader (interpolation qualifiers must match before 4.30).
// mesa: accept
#version 130
centroid in vec4 v;
void main() {
    gl_FragColor = v;
}
