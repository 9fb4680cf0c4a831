// shadow2D(sampler2DShadow, vec2): the coordinate carries the reference in its third component. GLSL 1.10 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(17): error: no matching function for call to `shadow2D(sampler2DShadow, vec2)'; candidates are:
#version 110
uniform sampler2DShadow s;
void main() {
    gl_FragColor = shadow2D(s, vec2(0.5));
}
