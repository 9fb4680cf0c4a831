// An input read by the fragment shader that the vertex shader does not declare (link: 1.10/1.20 error; Mesa 1.30+?).
// mesa: accept
#version 410
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
