// textureSize(samplerCube, int) returns ivec2. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform samplerCube s;
void main() {
    ivec2 z = textureSize(s, 0);
    gl_FragColor = texture(s, vec3(0.0, 0.0, 1.0)) * float(z.x);
}
