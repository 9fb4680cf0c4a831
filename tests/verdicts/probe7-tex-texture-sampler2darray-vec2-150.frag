// texture(sampler2DArray, vec2): the layer is the third component. GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(6): error: no matching function for call to `texture(sampler2DArray, vec2)'; candidates are:
#version 150
out vec4 c;
uniform sampler2DArray s;
void main() {
    c = texture(s, vec2(0.5));
}
