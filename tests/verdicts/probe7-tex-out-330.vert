// A sampler as a vertex shader output. GLSL 3.30 §4.3.6 "Outputs"
// mesa: reject: 0:4(1): error: illegal type for a varying variable
#version 330
out sampler2D o;
void main() {
    gl_Position = vec4(0.0);
}
