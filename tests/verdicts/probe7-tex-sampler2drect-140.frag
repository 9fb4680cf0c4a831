// sampler2DRect with texture(sampler2DRect, vec2) (unnormalised coordinates). GLSL 1.40 §4.1.7 "Samplers"
// mesa: accept
#version 140
out vec4 c;
uniform sampler2DRect s;
void main() {
    c = texture(s, vec2(1.0));
}
