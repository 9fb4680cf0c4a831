// Fragment output array indexed dynamically (GLSL §4.3.4).
// mesa: accept
#version 330
uniform int k;
out vec4 o[4];
void main() {
    for (int i = 0; i < 4; i++) o[i] = vec4(0.0);
    o[k] = vec4(1.0);
}
