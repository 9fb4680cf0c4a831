// `const out` (GLSL §4.3: only one storage qualifier; error).
// mesa: reject: 0:4(1): error: duplicate storage qualifier
#version 330
const out vec4 v = vec4(1.0);
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
