// A local sampler variable, without an initializer. GLSL 1.10 §4.1.7 "Samplers"
// mesa: reject: 0:6(2): error: image/sampler variables may only be declared as function parameters or uniform-qualified global variables
#version 110
uniform sampler2D s;
void main() {
    sampler2D t;
    gl_FragColor = texture2D(s, vec2(0.5));
}
