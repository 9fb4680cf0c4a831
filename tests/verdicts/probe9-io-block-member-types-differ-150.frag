// Output/input blocks whose member types differ (GLSL §4.3.7: link error).
// mesa: reject: error: definitions of interface block `Data' do not match
#version 150
in Data { vec3 v; } d;
out vec4 fragColor;
void main() {
    fragColor = vec4(d.v, 1.0);
}
