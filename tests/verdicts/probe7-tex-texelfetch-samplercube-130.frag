// There is no texelFetch for samplerCube. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(17): error: no matching function for call to `texelFetch(samplerCube, ivec3, int)'; candidates are:
#version 130
uniform samplerCube s;
void main() {
    gl_FragColor = texelFetch(s, ivec3(0), 0);
}
