// The same varying name with different types in the two stages (link error: types must match).
// mesa: reject: error: vertex shader output `v' declared as type `vec4', but fragment shader input declared as type `vec3'
#version 110
varying vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
