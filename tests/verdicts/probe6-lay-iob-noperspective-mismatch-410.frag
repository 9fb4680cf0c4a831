// A block member `noperspective` in one stage and `smooth` in the other. GLSL 4.10 §4.3.9
// mesa: reject: error: definitions of interface block `V' do not match
#version 410
in V { smooth vec4 a; } vin;
out vec4 color;
void main() { color = vin.a; }
