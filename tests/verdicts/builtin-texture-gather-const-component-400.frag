// The component of textureGather may be any constant integral expression (a const variable, arithmetic)
// mesa: accept
#version 400
uniform sampler2D s;
const int blue = 2;
in vec2 p;
out vec4 colour;
void main() {
    colour = textureGather(s, p, blue) + textureGather(s, p, blue + 1);
}
