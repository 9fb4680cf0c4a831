// A uniform block member is read-only. GLSL 1.40 §4.3.5 "Uniform"
// mesa: reject: 0:7(2): error: assignment to read-only variable 'a'
#version 140
out vec4 colour;
uniform Block { float a; };
void main() {
    a = 1.0;
    colour = vec4(a);
}
