// textureSize(samplerBuffer) returns int and takes no lod. GLSL 1.40 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 140
out vec4 c;
uniform samplerBuffer s;
void main() {
    int z = textureSize(s);
    c = vec4(float(z));
}
