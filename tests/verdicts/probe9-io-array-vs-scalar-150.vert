// A varying that is an array in the vertex stage and a scalar in the fragment stage (link: types must match).
// mesa: reject: error: vertex shader output `v' declared as type `float[2]', but fragment shader input declared as type `float'
#version 150
out float v[2];
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v[0] = 1.0; v[1] = 0.5;
}
