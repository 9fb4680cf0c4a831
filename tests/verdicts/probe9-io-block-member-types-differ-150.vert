// Output/input blocks whose member types differ (GLSL §4.3.7: link error).
// mesa: reject: error: definitions of interface block `Data' do not match
#version 150
out Data { vec4 v; } d;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    d.v = vec4(1.0);
}
