// A bool varying (GLSL §4.3.4/§4.3.6: outputs/varyings cannot be bool; compile error).
// mesa: reject: 0:4(1): error: illegal type for a varying variable
#version 110
varying bool v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = true;
}
