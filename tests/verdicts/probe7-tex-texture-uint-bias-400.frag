// texture with a uint bias argument (uint converts to float). GLSL 4.00 §4.1.10 "Implicit Conversions"
// mesa: accept
#version 400
out vec4 c;
uniform sampler2D s;
void main() {
    c = texture(s, vec2(0.5), 1u);
}
