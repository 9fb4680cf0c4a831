// A sampler uniform with an initializer (1.20 allows uniform initializers, but not for samplers). GLSL 1.20 §4.3.5 "Uniform"
// mesa: reject: 0:4(23): error: cannot initialize s variable opaque
#version 120
uniform sampler2D s = 0;
void main() {
    gl_FragColor = texture2D(s, vec2(0.5));
}
