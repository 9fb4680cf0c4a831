// textureSize(samplerCube, int) returns ivec2, which does not convert to ivec3. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(2): error: initializer of type ivec2 cannot be assigned to variable of type ivec3
#version 130
uniform samplerCube s;
void main() {
    ivec3 z = textureSize(s, 0);
    gl_FragColor = texture(s, vec3(0.0, 0.0, 1.0)) * float(z.x);
}
