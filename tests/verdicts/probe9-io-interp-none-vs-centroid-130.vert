// vec4 varying: `no qualifier` in the vertex shader, `centroid` in the fragment shader (interpolation qualifiers must match before 4.30).
// mesa: accept
#version 130
out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
