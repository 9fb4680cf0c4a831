// texture2DRect in a 1.50 core shader (the extension is always on in Mesa). ARB_texture_rectangle
// mesa: accept
#version 150
uniform sampler2DRect s;
out vec4 c;
void main() { c = texture2DRect(s, vec2(1.0)); }
