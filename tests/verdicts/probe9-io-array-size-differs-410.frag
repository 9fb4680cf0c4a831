// The same array varying declared with different sizes in the two stages (GLSL §4.3.4 / link: types must match).
// mesa: reject: error: vertex shader output `v' declared as type `float[3]', but fragment shader input declared as type `float[2]'
#version 410
in float v[2];
out vec4 fragColor;
void main() {
    fragColor = vec4(v[0], v[1], 0.0, 1.0);
}
