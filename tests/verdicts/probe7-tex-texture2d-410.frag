// texture2D in 4.10 core: a compatibility-profile name, though Mesa keeps the 1.x names in core shaders until 4.20. GLSL 4.10 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 410
out vec4 c;
uniform sampler2D s;
void main() {
    c = texture2D(s, vec2(0.5));
}
