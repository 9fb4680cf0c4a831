// textureCubeLod in a 1.20 fragment shader: the Lod built-ins are vertex-only. GLSL 1.20 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(17): error: no function with name 'textureCubeLod'
#version 120
uniform samplerCube s;
void main() {
    gl_FragColor = textureCubeLod(s, vec3(0.0, 0.0, 1.0), 0.0);
}
