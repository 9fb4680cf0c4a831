// A vertex input location past GL_MAX_VERTEX_ATTRIBS is an error. GLSL 3.30 §4.3.8.1
// mesa: reject: error: invalid explicit location 64 specified for `p'
#version 330

out vec4 color;
void main() { color = vec4(1.0); }
