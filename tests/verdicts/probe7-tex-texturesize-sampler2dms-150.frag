// textureSize(sampler2DMS) returns ivec2 and takes no lod. GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 150
out vec4 c;
uniform sampler2DMS s;
void main() {
    ivec2 z = textureSize(s);
    c = vec4(vec2(z), 0.0, 1.0);
}
