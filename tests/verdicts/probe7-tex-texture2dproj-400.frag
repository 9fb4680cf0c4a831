// texture2DProj in 4.00 core: a compatibility-profile name, though Mesa keeps the 1.x names in core shaders until 4.20. GLSL 4.00 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2D s;
void main() {
    c = texture2DProj(s, vec3(0.5, 0.5, 1.0));
}
