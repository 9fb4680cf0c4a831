// textureGather(samplerCubeShadow, vec3, float refZ). GLSL 4.10 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 410
out vec4 c;
uniform samplerCubeShadow s;
void main() {
    c = textureGather(s, vec3(0.0, 0.0, 1.0), 0.5);
}
