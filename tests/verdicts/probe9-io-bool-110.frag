// A bool varying (GLSL §4.3.4/§4.3.6: outputs/varyings cannot be bool; compile error).
// mesa: reject: 0:4(1): error: illegal type for a varying variable
#version 110
varying bool v;
void main() {
    gl_FragColor = v ? vec4(1.0) : vec4(0.0);
}
