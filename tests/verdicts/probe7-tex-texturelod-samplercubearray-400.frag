// textureLod(samplerCubeArray, vec4, float). GLSL 4.00 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 400
out vec4 c;
uniform samplerCubeArray s;
void main() {
    c = textureLod(s, vec4(0.0, 0.0, 1.0, 1.0), 0.0);
}
