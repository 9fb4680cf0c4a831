// The same block in both stages with different members, unused in the fragment stage. GLSL 4.10 §4.3.7
// mesa: reject: error: definitions of uniform block `B' do not match
#version 410
uniform B { float z; };
out vec4 color;
void main() { color = vec4(1.0); }
