// A flat int input read by the fragment shader that the vertex shader does not declare.
// mesa: accept
#version 150
flat in int v;
out vec4 fragColor;
void main() {
    fragColor = vec4(float(v));
}
