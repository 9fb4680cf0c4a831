// A local array of samplers. GLSL 4.00 §4.1.7 "Samplers"
// mesa: reject: 0:7(2): error: image/sampler variables may only be declared as function parameters or uniform-qualified global variables
#version 400
out vec4 c;
uniform sampler2D s;
void main() {
    sampler2D t[2];
    c = texture(s, vec2(0.5));
}
