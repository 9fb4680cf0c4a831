// Comparing samplers with !=. GLSL 1.10 §4.1.7 "Samplers"
// mesa: reject: 0:7(6): error: opaque type comparisons forbidden
#version 110
uniform sampler2D a;
uniform sampler2D b;
void main() {
    if (a != b)
        gl_FragColor = texture2D(a, vec2(0.5));
    else
        gl_FragColor = texture2D(b, vec2(0.5));
}
