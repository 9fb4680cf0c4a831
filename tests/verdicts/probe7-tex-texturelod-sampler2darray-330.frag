// textureLod(sampler2DArray, vec3, float). GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 330
out vec4 c;
uniform sampler2DArray s;
void main() {
    c = textureLod(s, vec3(0.5, 0.5, 1.0), 2.0);
}
