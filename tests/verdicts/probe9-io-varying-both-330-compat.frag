// `varying` in both stages (deprecated 1.30, not in 1.40+ core).
// mesa: accept
#version 330 compatibility
varying vec4 v;
void main() {
    gl_FragColor = v;
}
