// texture(sampler2DShadow, vec2): the reference is the third component. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(22): error: no matching function for call to `texture(sampler2DShadow, vec2)'; candidates are:
#version 130
uniform sampler2DShadow s;
void main() {
    gl_FragColor = vec4(texture(s, vec2(0.5)));
}
