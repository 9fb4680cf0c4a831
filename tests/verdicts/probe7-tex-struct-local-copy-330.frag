// A local copy of a struct holding a sampler: samplers can only be uniforms or parameters. GLSL 3.30 §4.1.7 "Samplers"
// mesa: reject: 0:8(2): error: image/sampler variables may only be declared as function parameters or uniform-qualified global variables
#version 330
out vec4 c;
struct S { sampler2D t; };
uniform S u;
void main() {
    S v = u;
    c = texture(v.t, vec2(0.5));
}
