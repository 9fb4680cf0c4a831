// textureGather is not a built-in function of GLSL 3.30 (it comes with GLSL 4.00 or GL_ARB_texture_gather)
// mesa: reject: 0:8(11): error: no function with name 'textureGather'
#version 330
uniform sampler2D s;
in vec2 p;
out vec4 colour;
void main() {
    colour = textureGather(s, p);
}
