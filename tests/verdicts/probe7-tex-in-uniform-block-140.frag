// A sampler member of a uniform block in 1.40. GLSL 1.40 §4.3.5.1 "Uniform Blocks"
// mesa: reject: 0:5(23): error: uniform/buffer in non-default interface block contains opaque variable
#version 140
out vec4 c;
uniform B { sampler2D t; vec4 k; };
void main() {
    c = texture(t, vec2(0.5)) + k;
}
