// textureQueryLevels arrives in 4.30. GLSL 4.30 §8.9.1 "Texture Query Functions"
// mesa: reject: 0:7(10): error: no function with name 'textureQueryLevels'
#version 410
out vec4 c;
uniform sampler2D s;
void main() {
    int n = textureQueryLevels(s);
    c = vec4(float(n));
}
