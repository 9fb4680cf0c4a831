// texture2D(sampler2D, vec3): the coordinate is vec2. GLSL 1.10 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(17): error: no matching function for call to `texture2D(sampler2D, vec3)'; candidates are:
#version 110
uniform sampler2D s;
void main() {
    gl_FragColor = texture2D(s, vec3(0.5));
}
