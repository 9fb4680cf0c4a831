// There is no textureProj for sampler2DArray. GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(6): error: no matching function for call to `textureProj(sampler2DArray, vec4)'; candidates are:
#version 150
out vec4 c;
uniform sampler2DArray s;
void main() {
    c = textureProj(s, vec4(0.5, 0.5, 0.0, 1.0));
}
