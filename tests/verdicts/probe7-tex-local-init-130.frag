// A local sampler variable initialised from a uniform. GLSL 1.30 §4.1.7 "Samplers"
// mesa: reject: 0:6(2): error: image/sampler variables may only be declared as function parameters or uniform-qualified global variables
#version 130
uniform sampler2D s;
void main() {
    sampler2D t = s;
    gl_FragColor = texture(t, vec2(0.5));
}
