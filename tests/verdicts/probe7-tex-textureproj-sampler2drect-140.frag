// textureProj(sampler2DRect, vec3). GLSL 1.40 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 140
out vec4 c;
uniform sampler2DRect s;
void main() {
    c = textureProj(s, vec3(1.0, 1.0, 1.0));
}
