// textureCube in 3.30 compatibility. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 330 compatibility
uniform samplerCube s;
void main() {
    gl_FragColor = textureCube(s, vec3(0.0, 0.0, 1.0));
}
