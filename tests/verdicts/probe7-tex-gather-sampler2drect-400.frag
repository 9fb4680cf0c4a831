// textureGather(sampler2DRect, vec2). GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2DRect s;
void main() {
    c = textureGather(s, vec2(1.0));
}
