// textureGather with a component on isampler2DRect returns ivec4. GLSL 4.00 §8.9.3
// mesa: accept
#version 400
uniform isampler2DRect s;
out vec4 c;
void main() { ivec4 g = textureGather(s, vec2(4.0), 3); c = vec4(g); }
