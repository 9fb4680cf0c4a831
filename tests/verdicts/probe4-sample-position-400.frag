// gl_SamplePosition is a vec2 in the pixel (GLSL 4.00 §7.1).
// mesa: accept
#version 400
out vec4 c;
void main() {
    c = vec4(gl_SamplePosition, gl_SamplePosition.yx);
}
