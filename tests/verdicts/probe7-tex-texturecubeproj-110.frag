// There is no textureCubeProj. GLSL 1.10 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(17): error: no function with name 'textureCubeProj'
#version 110
uniform samplerCube s;
void main() {
    gl_FragColor = textureCubeProj(s, vec4(0.0, 0.0, 1.0, 1.0));
}
