// isampler2DRect with texture returns ivec4. GLSL 1.40 §4.1.7 "Samplers"
// mesa: accept
#version 140
out vec4 c;
uniform isampler2DRect s;
void main() {
    ivec4 r = texture(s, vec2(1.0));
    c = vec4(r);
}
