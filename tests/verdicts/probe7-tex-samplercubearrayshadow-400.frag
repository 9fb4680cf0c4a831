// texture(samplerCubeArrayShadow, vec4, float compare) returns float. GLSL 4.00 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 400
out vec4 c;
uniform samplerCubeArrayShadow s;
void main() {
    c = vec4(texture(s, vec4(0.0, 0.0, 1.0, 0.0), 0.5));
}
