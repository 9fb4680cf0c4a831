// gl_MaxLights is fixed-function state: gone from GLSL 1.40 (no compatibility profile there). GLSL 1.40 §7.4 "Built-In Constants"
// mesa: reject: 0:6(22): error: `gl_MaxLights' undeclared
#version 140
out vec4 colour;
void main() {
    colour = vec4(float(gl_MaxLights));
}
