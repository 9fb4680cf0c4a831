// textureProjLod(sampler2D, vec4, float) in a fragment shader. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler2D s;
void main() {
    gl_FragColor = textureProjLod(s, vec4(0.5, 0.5, 0.0, 1.0), 0.0);
}
