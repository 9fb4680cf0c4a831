// isampler2D with texture returns ivec4. GLSL 1.30 §4.1.7 "Samplers"
// mesa: accept
#version 130
uniform isampler2D s;
void main() {
    ivec4 r = texture(s, vec2(0.5));
    gl_FragColor = vec4(r);
}
