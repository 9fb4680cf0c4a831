// A global sampler without the uniform qualifier. GLSL 1.30 §4.1.7 "Samplers"
// mesa: reject: 0:4(1): error: image/sampler variables may only be declared as function parameters or uniform-qualified global variables
#version 130
sampler2D g;
void main() {
    gl_FragColor = texture(g, vec2(0.5));
}
