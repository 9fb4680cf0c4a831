// The same varying name with different types in the two stages (link error: types must match).
// mesa: reject: error: vertex shader output `v' declared as type `vec4', but fragment shader input declared as type `vec3'
#version 150
in vec3 v;
out vec4 fragColor;
void main() {
    fragColor = vec4(v, 1.0);
}
