// textureGather(sampler2DShadow, vec2, int): the int reference converts to the float refZ. GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2DShadow s;
void main() {
    c = textureGather(s, vec2(0.5), 1);
}
