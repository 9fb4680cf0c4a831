// Vertex output declared, never written; fragment shader reads it (allowed, undefined value).
// mesa: reject: error: fragment shader varying v not written by vertex shader
#version 110
varying vec4 v;
void main() {
    gl_FragColor = v;
}
