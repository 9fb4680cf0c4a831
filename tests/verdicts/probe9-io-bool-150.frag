// A bool varying (GLSL §4.3.4/§4.3.6: outputs/varyings cannot be bool; compile error).
// mesa: reject: 0:4(1): error: illegal type for a varying variable
#version 150
flat in bool v;
out vec4 fragColor;
void main() {
    fragColor = v ? vec4(1.0) : vec4(0.0);
}
