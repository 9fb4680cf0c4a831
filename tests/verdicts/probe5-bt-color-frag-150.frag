// gl_Color in the fragment shader is a compatibility-profile input. GLSL 1.50 §7.6 "Varying Variables"
// mesa: reject: 0:6(6): error: `gl_Color' undeclared
#version 150
out vec4 c;
void main() {
    c = gl_Color * 0.5;
}
