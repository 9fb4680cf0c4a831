// Two `out vec4` fragment outputs without layout(location) (GLSL 1.30 §4.3.4: locations assigned via glBindFragDataLocation).
// mesa: accept
#version 330
out vec4 a;
out vec4 b;
void main() {
    a = vec4(1.0);
    b = vec4(0.5);
}
