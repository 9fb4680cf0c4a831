// Assigning one sampler uniform to another. GLSL 1.10 §4.1.7 "Samplers"
// mesa: reject: 0:7(2): error: assignment to read-only variable 'a'
#version 110
uniform sampler2D a;
uniform sampler2D b;
void main() {
    a = b;
    gl_FragColor = texture2D(a, vec2(0.5));
}
