// textureQueryLod is available only in fragment shaders. GLSL 4.00 §8.9.1 "Texture Query Functions"
// mesa: reject: 0:6(11): error: no function with name 'textureQueryLod'
#version 400
out vec4 c;
void main() {
    c = vec4(1.0);
}
