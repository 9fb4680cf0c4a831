// An input read by the fragment shader that the vertex shader does not declare (link: 1.10/1.20 error; Mesa 1.30+?).
// mesa: reject: error: fragment shader varying v not written by vertex shader
#version 110
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
