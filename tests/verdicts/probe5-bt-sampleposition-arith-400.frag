// gl_SamplePosition (a vec2) in vec2 arithmetic. GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
out vec4 c;
void main() {
    vec2 p = gl_SamplePosition * 2.0 - 1.0;
    c = vec4(p, 0.0, 1.0);
}
