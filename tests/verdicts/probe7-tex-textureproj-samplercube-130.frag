// There is no textureProj for samplerCube. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(17): error: no matching function for call to `textureProj(samplerCube, vec4)'; candidates are:
#version 130
uniform samplerCube s;
void main() {
    gl_FragColor = textureProj(s, vec4(0.0, 0.0, 1.0, 1.0));
}
