// GL_ARB_texture_rectangle brings sampler2DRect and texture2DRect to 1.10. ARB_texture_rectangle
// mesa: accept
#version 110
#extension GL_ARB_texture_rectangle : require
uniform sampler2DRect s;
void main() {
    gl_FragColor = texture2DRect(s, vec2(1.0));
}
