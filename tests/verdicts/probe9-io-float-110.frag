// A float varying written by the vertex shader and read by the fragment shader (GLSL §4.3 storage qualifiers).
// mesa: accept
#version 110
varying float v;
void main() {
    gl_FragColor = vec4(v);
}
