// A vertex input location past GL_MAX_VERTEX_ATTRIBS is an error. GLSL 3.30 §4.3.8.1
// mesa: reject: error: invalid explicit location 64 specified for `p'
#version 330
layout(location = 64) in vec4 p;
void main() { gl_Position = p; }
