// There is no textureLod for samplerCubeShadow in 1.30. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(22): error: no matching function for call to `textureLod(samplerCubeShadow, vec4, float)'; candidates are:
#version 130
uniform samplerCubeShadow s;
void main() {
    gl_FragColor = vec4(textureLod(s, vec4(0.0, 0.0, 1.0, 0.5), 0.0));
}
