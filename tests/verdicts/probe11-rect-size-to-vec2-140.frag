// textureSize of a rectangle texture converted implicitly to vec2. GLSL 1.40 §4.1.10
// mesa: accept
#version 140
uniform sampler2DRect s;
out vec4 c;
void main() { vec2 z = textureSize(s); c = texture(s, z * 0.5); }
