// texture2DRectProj with a vec4 in GLSL 1.10. ARB_texture_rectangle
// mesa: accept
#version 110
#extension GL_ARB_texture_rectangle : require
uniform sampler2DRect s;
void main() { gl_FragColor = texture2DRectProj(s, vec4(2.0, 2.0, 0.0, 2.0)) + texture2DRectProj(s, vec3(1.0)); }
