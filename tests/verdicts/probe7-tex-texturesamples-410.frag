// textureSamples arrives in 4.50. GLSL 4.50 §8.9.1 "Texture Query Functions"
// mesa: reject: 0:7(10): error: no function with name 'textureSamples'
#version 410
out vec4 c;
uniform sampler2DMS s;
void main() {
    int n = textureSamples(s);
    c = vec4(float(n));
}
