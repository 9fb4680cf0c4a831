// sampler2DRect in 1.30 without the extension (core in 1.40). GLSL 1.40 §4.1.7 "Samplers"
// mesa: accept
#version 130
uniform sampler2DRect s;
void main() {
    gl_FragColor = texture(s, vec2(1.0));
}
