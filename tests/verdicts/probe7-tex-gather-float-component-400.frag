// textureGather with a float component: the component is int and float does not convert to int. GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: reject: 0:7(6): error: no matching function for call to `textureGather(sampler2D, vec2, float)'; candidates are:
#version 400
out vec4 c;
uniform sampler2D s;
void main() {
    c = textureGather(s, vec2(0.5), 1.0);
}
