// A sampler declared as a vertex attribute. GLSL 1.20 §4.3.3 "Attribute"
// mesa: reject: 0:4(1): error: image/sampler variables may only be declared as function parameters or uniform-qualified global variables
#version 120
void main() {
    gl_FragColor = vec4(1.0);
}
