// A non-uniform global of a struct type holding a sampler. GLSL 1.10 §4.1.7 "Samplers"
// mesa: reject: 0:5(1): error: image/sampler variables may only be declared as function parameters or uniform-qualified global variables
#version 110
struct S { sampler2D t; };
S g;
void main() {
    gl_FragColor = vec4(1.0);
}
