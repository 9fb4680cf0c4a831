// A sampler as a vertex shader output. GLSL 3.30 §4.3.6 "Outputs"
// mesa: reject: 0:4(1): error: illegal type for a varying variable
#version 330
out vec4 c;
void main() {
    c = vec4(1.0);
}
