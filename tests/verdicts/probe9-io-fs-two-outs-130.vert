// Two `out vec4` fragment outputs without layout(location) (GLSL 1.30 §4.3.4: locations assigned via glBindFragDataLocation).
// mesa: accept
#version 130
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
