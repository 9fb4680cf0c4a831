// A flat int input read by the fragment shader that the vertex shader does not declare.
// mesa: accept
#version 150
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
