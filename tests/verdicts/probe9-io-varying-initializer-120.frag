// A varying with an initializer (GLSL §4.3.6: error).
// mesa: reject: 0:4(18): error: cannot initialize vertex shader output v
#version 120
varying vec4 v;
void main() {
    gl_FragColor = v;
}
