// A matrix member `row_major` in one stage and `column_major` in the other. GLSL 3.30 §4.3.7
// mesa: reject: error: definitions of uniform block `B' do not match
#version 330
uniform B { layout(row_major) mat4 m; };
void main() { gl_Position = m[0]; }
