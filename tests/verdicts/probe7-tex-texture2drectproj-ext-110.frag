// GL_ARB_texture_rectangle's texture2DRectProj(sampler2DRect, vec3). ARB_texture_rectangle
// mesa: accept
#version 110
#extension GL_ARB_texture_rectangle : require
uniform sampler2DRect s;
void main() {
    gl_FragColor = texture2DRectProj(s, vec3(1.0, 1.0, 1.0));
}
