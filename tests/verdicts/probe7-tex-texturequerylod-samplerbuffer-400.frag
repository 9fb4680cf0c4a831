// There is no textureQueryLod for samplerBuffer. GLSL 4.00 §8.9.1 "Texture Query Functions"
// mesa: reject: 0:7(11): error: no matching function for call to `textureQueryLod(samplerBuffer, float)'; candidates are:
#version 400
out vec4 c;
uniform samplerBuffer s;
void main() {
    vec2 l = textureQueryLod(s, 0.5);
    c = vec4(l, 0.0, 1.0);
}
