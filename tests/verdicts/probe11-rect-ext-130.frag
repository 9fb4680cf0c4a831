// texture() on sampler2DRect in 1.30 with GL_ARB_texture_rectangle. ARB_texture_rectangle
// mesa: accept
#version 130
#extension GL_ARB_texture_rectangle : enable
uniform sampler2DRect s;
out vec4 c;
void main() { c = texture(s, vec2(1.0)) + texture2DRect(s, vec2(2.0)); }
