// texture2DLod with an int lod: 1.20 converts int to float implicitly. GLSL 1.20 §4.1.10 "Implicit Conversions"
// mesa: accept
#version 120
void main() {
    gl_FragColor = vec4(1.0);
}
