// textureLod(isampler3D, vec3, float) returns ivec4. GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 150
out vec4 c;
uniform isampler3D s;
void main() {
    ivec4 r = textureLod(s, vec3(0.5), 0.0);
    c = vec4(r);
}
