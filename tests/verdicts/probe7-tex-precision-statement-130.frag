// A default precision statement for sampler2D. GLSL 1.30 §4.5.3 "Default Precision Qualifiers"
// mesa: accept
#version 130
precision highp sampler2D;
uniform sampler2D s;
void main() {
    gl_FragColor = texture(s, vec2(0.5));
}
