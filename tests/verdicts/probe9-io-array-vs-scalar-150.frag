// A varying that is an array in the vertex stage and a scalar in the fragment stage (link: types must match).
// mesa: reject: error: vertex shader output `v' declared as type `float[2]', but fragment shader input declared as type `float'
#version 150
in float v;
out vec4 fragColor;
void main() {
    fragColor = vec4(v);
}
