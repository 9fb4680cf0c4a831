// GLSL 1.40 removed the fixed-function state (core)
// mesa: reject: 0:6(11): error: `gl_LightSource' undeclared
#version 140
out vec4 colour;
void main() {
    colour = gl_LightSource[0].diffuse;
}
