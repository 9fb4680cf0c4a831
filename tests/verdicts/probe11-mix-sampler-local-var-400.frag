// a local variable of sampler type. GLSL 4.00 §4.1.7
// mesa: reject: 0:6(15): error: image/sampler variables may only be declared as function parameters or uniform-qualified global variables
#version 400
uniform sampler2DRect r;
out vec4 c;
void main() { sampler2DRect t = r; c = texture(t, vec2(1.0)); }
