// `#pragma STDGL invariant(all)` makes every vertex output invariant, matching an invariant input. GLSL 1.20 §4.6.1 "The Invariant Qualifier"
// mesa: accept
#version 120
invariant varying float v;
void main() {
    gl_FragColor = vec4(v);
}
