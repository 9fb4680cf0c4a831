// `centroid varying` in the vertex shader only, plain in the fragment shader (1.20).
// mesa: accept
#version 120
varying vec4 v;
void main() {
    gl_FragColor = v;
}
