// A sampler converted to int by a constructor. GLSL 1.30 §5.4.1 "Conversion and Scalar Constructors"
// mesa: reject: 0:6(10): error: cannot construct `int' from a non-numeric data type
#version 130
uniform sampler2D a;
void main() {
    int n = int(a);
    gl_FragColor = texture(a, vec2(0.5)) * float(n);
}
