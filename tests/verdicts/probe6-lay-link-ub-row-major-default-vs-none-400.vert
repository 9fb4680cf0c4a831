// `layout(row_major) uniform;` in one stage only: the blocks differ in matrix layout. GLSL 4.00 §4.3.8.3
// mesa: reject: error: definitions of uniform block `B' do not match
#version 400
layout(row_major) uniform;
uniform B { mat4 m; };
void main() { gl_Position = m[0]; }
