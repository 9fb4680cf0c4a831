// shadow2DRect returns a vec4. ARB_texture_rectangle
// mesa: accept
#version 120
uniform sampler2DRectShadow s;
void main() { vec4 v = shadow2DRect(s, vec3(1.0, 1.0, 0.5)); gl_FragColor = v; }
