// The fragment shader assigns to its `in` (read-only; error).
// mesa: reject: 0:7(15): error: assignment to read-only variable 'v'
#version 330
in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = (v = vec4(0.5));
}
