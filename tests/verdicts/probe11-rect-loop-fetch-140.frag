// texelFetch on sampler2DRect in a loop. GLSL 1.40 §8.7
// mesa: accept
#version 140
uniform sampler2DRect s;
out vec4 c;
void main() {
    vec4 a = vec4(0.0);
    ivec2 z = textureSize(s);
    for (int i = 0; i < 4; i++) a += texelFetch(s, ivec2(i, z.y - 1 - i));
    c = a;
}
