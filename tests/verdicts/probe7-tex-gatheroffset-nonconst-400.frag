// textureGatherOffset's offset need not be constant in 4.00 ("offset ... may be variable"). GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2D s;
uniform ivec2 o;
void main() {
    c = textureGatherOffset(s, vec2(0.5), o);
}
