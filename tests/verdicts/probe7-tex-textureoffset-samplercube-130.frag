// There is no textureOffset for samplerCube. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(17): error: no matching function for call to `textureOffset(samplerCube, vec3, ivec3)'; candidates are:
#version 130
uniform samplerCube s;
void main() {
    gl_FragColor = textureOffset(s, vec3(0.0, 0.0, 1.0), ivec3(1));
}
