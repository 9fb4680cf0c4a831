// textureProj(sampler2DShadow, vec4) returns float. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler2DShadow s;
void main() {
    gl_FragColor = vec4(textureProj(s, vec4(0.5, 0.5, 0.5, 1.0)));
}
