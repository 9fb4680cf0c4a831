// `centroid varying` in the vertex shader only, plain in the fragment shader (1.20).
// mesa: accept
#version 120
centroid varying vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
