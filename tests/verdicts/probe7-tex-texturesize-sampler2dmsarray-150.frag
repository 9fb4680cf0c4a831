// textureSize(sampler2DMSArray) returns ivec3. GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 150
out vec4 c;
uniform sampler2DMSArray s;
void main() {
    ivec3 z = textureSize(s);
    c = vec4(vec3(z), 1.0);
}
