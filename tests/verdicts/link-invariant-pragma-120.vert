// `#pragma STDGL invariant(all)` makes every vertex output invariant, matching an invariant input. GLSL 1.20 §4.6.1 "The Invariant Qualifier"
// mesa: accept
#version 120
#pragma STDGL invariant(all)
varying float v;
void main() {
    v = 1.0;
    gl_Position = vec4(0.0);
}
