// gl_DepthRange.near, .far and .diff are floats. GLSL 1.50 §7.5 "Built-In Uniform State"
// mesa: accept
#version 150
out vec4 c;
void main() {
    float d = gl_DepthRange.near + gl_DepthRange.far * 0.5 - gl_DepthRange.diff;
    c = vec4(d);
}
