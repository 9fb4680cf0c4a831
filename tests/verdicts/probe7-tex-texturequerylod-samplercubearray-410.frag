// textureQueryLod(samplerCubeArray, vec3). GLSL 4.10 §8.9.1 "Texture Query Functions"
// mesa: accept
#version 410
out vec4 c;
uniform samplerCubeArray s;
void main() {
    vec2 l = textureQueryLod(s, vec3(0.0, 0.0, 1.0));
    c = vec4(l, 0.0, 1.0);
}
