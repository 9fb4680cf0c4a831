// `varying` in both stages (deprecated 1.30, not in 1.40+ core).
// mesa: accept
#version 150
varying vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
