// GL_ARB_texture_rectangle brings sampler2DRectShadow and shadow2DRect to 1.20. ARB_texture_rectangle
// mesa: accept
#version 120
#extension GL_ARB_texture_rectangle : require
uniform sampler2DRectShadow s;
void main() {
    gl_FragColor = shadow2DRect(s, vec3(1.0, 1.0, 0.5));
}
