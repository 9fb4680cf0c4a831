// textureQueryLod(sampler2DShadow, vec2): the coordinate has no reference. GLSL 4.00 §8.9.1 "Texture Query Functions"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2DShadow s;
void main() {
    vec2 l = textureQueryLod(s, vec2(0.5));
    c = vec4(l, texture(s, vec3(0.5)), 1.0);
}
