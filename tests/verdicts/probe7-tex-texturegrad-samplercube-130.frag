// textureGrad(samplerCube, vec3, vec3, vec3). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform samplerCube s;
void main() {
    gl_FragColor = textureGrad(s, vec3(0.0, 0.0, 1.0), vec3(0.01), vec3(0.01));
}
