// The same array varying declared with different sizes in the two stages (GLSL §4.3.4 / link: types must match).
// mesa: reject: error: vertex shader output `v' declared as type `float[3]', but fragment shader input declared as type `float[2]'
#version 150
out float v[3];
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v[0] = 1.0; v[1] = 0.5; v[2] = 0.25;
}
