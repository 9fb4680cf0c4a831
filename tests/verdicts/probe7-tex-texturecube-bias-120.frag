// textureCube(samplerCube, vec3, float bias). GLSL 1.20 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 120
uniform samplerCube s;
void main() {
    gl_FragColor = textureCube(s, vec3(0.0, 0.0, 1.0), 1.0);
}
