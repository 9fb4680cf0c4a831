// textureQueryLod(sampler2D, vec2) returns vec2. GLSL 4.00 §8.9.1 "Texture Query Functions"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2D s;
void main() {
    vec2 l = textureQueryLod(s, vec2(0.5));
    c = vec4(l, 0.0, 1.0);
}
