// gl_FragCoord.xy passed to `float f(in vec2 x)`. GLSL 1.40 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 140
out vec4 c;
float f(in vec2 x) { return x.x + x.y; }
void main() {
    c = vec4(f(gl_FragCoord.xy));
}
