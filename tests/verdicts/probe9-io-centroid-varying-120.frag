// `centroid varying` in GLSL 1.20 (§4.3.6: centroid added in 1.20).
// mesa: accept
#version 120
centroid varying vec4 v;
void main() {
    gl_FragColor = v;
}
