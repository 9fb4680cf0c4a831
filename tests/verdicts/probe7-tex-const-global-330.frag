// A const-qualified sampler. GLSL 3.30 §4.1.7 "Samplers"
// mesa: reject: 0:6(1): error: image/sampler variables may only be declared as function parameters or uniform-qualified global variables
#version 330
out vec4 c;
uniform sampler2D s;
const sampler2D k = s;
void main() {
    c = texture(k, vec2(0.5));
}
