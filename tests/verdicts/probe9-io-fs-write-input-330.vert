// The fragment shader assigns to its `in` (read-only; error).
// mesa: reject: 0:7(15): error: assignment to read-only variable 'v'
#version 330
out vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
