// texture(samplerCubeShadow, vec4, float bias) in a fragment shader. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform samplerCubeShadow s;
void main() {
    gl_FragColor = vec4(texture(s, vec4(0.0, 0.0, 1.0, 0.5), 1.0));
}
