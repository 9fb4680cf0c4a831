// gl_SamplePosition.x + gl_SamplePosition[1]. GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: accept
#version 400
out vec4 c;
void main() {
    float x = gl_SamplePosition.x + gl_SamplePosition[1];
    c = vec4(x);
}
