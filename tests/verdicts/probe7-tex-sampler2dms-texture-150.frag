// There is no texture() for sampler2DMS (multisample textures are only fetched). GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(6): error: no matching function for call to `texture(sampler2DMS, vec2)'; candidates are:
#version 150
out vec4 c;
uniform sampler2DMS s;
void main() {
    c = texture(s, vec2(0.5));
}
