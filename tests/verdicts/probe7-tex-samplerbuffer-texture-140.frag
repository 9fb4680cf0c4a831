// There is no texture() for samplerBuffer (only texelFetch and textureSize). GLSL 1.40 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(6): error: no matching function for call to `texture(samplerBuffer, float)'; candidates are:
#version 140
out vec4 c;
uniform samplerBuffer s;
void main() {
    c = texture(s, 0.5);
}
