// texture(sampler2DShadow, vec3) returns float, which does not convert to vec4 on assignment. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(2): error: initializer of type float cannot be assigned to variable of type vec4
#version 330
out vec4 c;
uniform sampler2DShadow s;
void main() {
    vec4 r = texture(s, vec3(0.5));
    c = r;
}
