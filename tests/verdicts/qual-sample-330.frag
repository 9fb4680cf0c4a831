// `sample` is a qualifier from GLSL 4.00 (ARB_sample_shading); before it is an identifier. GLSL 4.00 §4.3.4 "Inputs"
// mesa: reject: 0:4(1): error: syntax error, unexpected NEW_IDENTIFIER
#version 330
sample in vec4 c;
out vec4 colour;
void main() {
    colour = c;
}
