// `const varying` (error).
// mesa: reject: 0:4(1): error: duplicate storage qualifier
#version 110
const varying vec4 v = vec4(1.0);
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
