// A flat int array varying (GLSL §4.3.4).
// mesa: accept
#version 150
flat in int v[2];
out vec4 fragColor;
void main() {
    fragColor = vec4(float(v[0] + v[1]));
}
