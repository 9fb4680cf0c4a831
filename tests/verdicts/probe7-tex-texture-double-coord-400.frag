// texture with a dvec2 coordinate: double does not convert to float. GLSL 4.00 §4.1.10 "Implicit Conversions"
// mesa: reject: 0:7(6): error: no matching function for call to `texture(sampler2D, dvec2)'; candidates are:
#version 400
out vec4 c;
uniform sampler2D s;
void main() {
    c = texture(s, dvec2(0.5));
}
