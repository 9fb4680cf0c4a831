// texture(samplerCube, vec2): the coordinate is vec3. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(17): error: no matching function for call to `texture(samplerCube, vec2)'; candidates are:
#version 130
uniform samplerCube s;
void main() {
    gl_FragColor = texture(s, vec2(0.5));
}
