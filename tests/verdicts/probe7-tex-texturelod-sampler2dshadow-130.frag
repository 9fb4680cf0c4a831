// textureLod(sampler2DShadow, vec3, float) returns float. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler2DShadow s;
void main() {
    gl_FragColor = vec4(textureLod(s, vec3(0.5), 0.0));
}
