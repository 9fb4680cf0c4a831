// `varying` in both stages (deprecated 1.30, not in 1.40+ core).
// mesa: accept
#version 150
varying vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
