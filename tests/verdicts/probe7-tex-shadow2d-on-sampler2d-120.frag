// shadow2D on a plain sampler2D. GLSL 1.20 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(17): error: no matching function for call to `shadow2D(sampler2D, vec3)'; candidates are:
#version 120
uniform sampler2D s;
void main() {
    gl_FragColor = shadow2D(s, vec3(0.5));
}
