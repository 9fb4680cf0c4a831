// vec4 varying: `centroid` in the vertex shader, `no qualifier` in the fragment shader (GLSL ≤4.30 §4.3.9/§4.5: interpolation qualifiers must match).
// mesa: accept
#version 410
centroid out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
