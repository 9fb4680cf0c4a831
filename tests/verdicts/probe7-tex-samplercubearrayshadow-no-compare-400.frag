// texture(samplerCubeArrayShadow, vec4) without the compare argument has no overload. GLSL 4.00 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(11): error: no matching function for call to `texture(samplerCubeArrayShadow, vec4)'; candidates are:
#version 400
out vec4 c;
uniform samplerCubeArrayShadow s;
void main() {
    c = vec4(texture(s, vec4(0.0, 0.0, 1.0, 0.0)));
}
