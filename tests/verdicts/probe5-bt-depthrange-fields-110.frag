// gl_DepthRange.near, .far and .diff are floats. GLSL 1.10 §7.5 "Built-In Uniform State"
// mesa: accept
#version 110
void main() {
    float d = gl_DepthRange.near + gl_DepthRange.far * 0.5 - gl_DepthRange.diff;
    gl_FragColor = vec4(d);
}
