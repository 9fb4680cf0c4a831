// samplerCube with textureCube. GLSL 1.10 §4.1.7 "Samplers"
// mesa: accept
#version 110
uniform samplerCube s;
void main() {
    gl_FragColor = textureCube(s, vec3(0.0, 0.0, 1.0));
}
