// gl_DepthRange copied into a gl_DepthRangeParameters variable. GLSL 1.30 §7.5 "Built-In Uniform State"
// mesa: accept
#version 130
void main() {
    gl_DepthRangeParameters r = gl_DepthRange;
    gl_FragColor = vec4(r.near, r.far, r.diff, 1.0);
}
