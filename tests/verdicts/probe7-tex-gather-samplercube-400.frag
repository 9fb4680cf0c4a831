// textureGather(samplerCube, vec3). GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 400
out vec4 c;
uniform samplerCube s;
void main() {
    c = textureGather(s, vec3(0.0, 0.0, 1.0));
}
