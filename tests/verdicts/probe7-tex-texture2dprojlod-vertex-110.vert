// texture2DProjLod(sampler2D, vec4, float) in a vertex shader. GLSL 1.10 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 110
uniform sampler2D s;
void main() {
    gl_Position = texture2DProjLod(s, vec4(0.5, 0.5, 0.0, 1.0), 0.0);
}
