// The fragment stage of probe4-num-samples-vertex-400.vert.
// mesa: accept
#version 400
in float n;
out vec4 c;
void main() {
    c = vec4(n, float(gl_NumSamples), 0.0, 1.0);
}
