// textureGrad(samplerCubeShadow, vec4, vec3, vec3) returns float. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 330
out vec4 c;
uniform samplerCubeShadow s;
void main() {
    c = vec4(textureGrad(s, vec4(0.0, 0.0, 1.0, 0.5), vec3(0.01), vec3(0.01)));
}
