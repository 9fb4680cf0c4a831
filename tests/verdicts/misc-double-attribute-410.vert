// A dvec4 vertex input compiles from GLSL 4.10 (GL feeds it with glVertexAttribLPointer). GLSL 4.10 §4.3.4 "Inputs"
// mesa: accept
#version 410
in dvec4 position;
void main() {
    gl_Position = vec4(position);
}
