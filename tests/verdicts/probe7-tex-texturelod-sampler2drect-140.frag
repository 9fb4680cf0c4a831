// There is no textureLod for sampler2DRect (rectangle textures have no mipmaps). GLSL 1.40 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(6): error: no matching function for call to `textureLod(sampler2DRect, vec2, float)'; candidates are:
#version 140
out vec4 c;
uniform sampler2DRect s;
void main() {
    c = textureLod(s, vec2(1.0), 0.0);
}
