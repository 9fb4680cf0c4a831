// textureSize(samplerCubeArray, int) returns ivec3. GLSL 4.00 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 400
out vec4 c;
uniform samplerCubeArray s;
void main() {
    ivec3 z = textureSize(s, 0);
    c = vec4(vec3(z), 1.0);
}
