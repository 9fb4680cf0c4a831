// A vec3 varying written by the vertex shader and read by the fragment shader (GLSL §4.3 storage qualifiers).
// mesa: accept
#version 110
varying vec3 v;
void main() {
    gl_FragColor = vec4(v, 1.0);
}
