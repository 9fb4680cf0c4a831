// gl_MinProgramTexelOffset is not a built-in constant of GLSL 3.30 (Mesa has it from 4.20). GLSL 3.30 §7.4 "Built-In Constants"
// mesa: reject: 0:6(22): error: `gl_MinProgramTexelOffset' undeclared
#version 330
out vec4 colour;
void main() {
    colour = vec4(float(gl_MinProgramTexelOffset));
}
