// A sampler uniform initialised with another sampler. GLSL 4.10 §4.3.5 "Uniform"
// mesa: reject: 0:6(23): error: cannot initialize s variable opaque
#version 410
out vec4 c;
uniform sampler2D a;
uniform sampler2D s = a;
void main() {
    c = texture(s, vec2(0.5)) + texture(a, vec2(0.5));
}
