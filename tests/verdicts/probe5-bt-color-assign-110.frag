// gl_Color is a read-only fragment input: assigning to it is an error. GLSL 1.10 §7.6 "Varying Variables"
// mesa: reject: 0:5(2): error: assignment to read-only variable 'gl_Color'
#version 110
void main() {
    gl_Color = vec4(1.0);
    gl_FragColor = gl_Color;
}
