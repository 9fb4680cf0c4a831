// textureGather on a sampler array indexed with a uniform in 4.00. GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2D s[3];
uniform int i;
void main() {
    c = textureGather(s[i], vec2(0.5), 1);
}
