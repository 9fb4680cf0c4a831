// A sampler as a fragment shader input. GLSL 3.30 §4.3.4 "Inputs"
// mesa: reject: 0:5(1): error: illegal type for a varying variable
#version 330
out vec4 c;
in sampler2D i;
void main() {
    c = texture(i, vec2(0.5));
}
