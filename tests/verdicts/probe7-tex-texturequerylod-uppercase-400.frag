// textureQueryLOD (the extension's spelling) in 4.00 without the extension. GLSL 4.00 §8.9.1 "Texture Query Functions"
// mesa: reject: 0:7(11): error: no function with name 'textureQueryLOD'
#version 400
out vec4 c;
uniform sampler2D s;
void main() {
    vec2 l = textureQueryLOD(s, vec2(0.5));
    c = vec4(l, 0.0, 1.0);
}
