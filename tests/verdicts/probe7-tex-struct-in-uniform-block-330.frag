// A sampler inside a uniform block is an error (blocks hold no opaque types). GLSL 3.30 §4.3.7 "Interface Blocks"
// mesa: reject: 0:5(23): error: uniform/buffer in non-default interface block contains opaque variable
#version 330
out vec4 c;
uniform B { sampler2D t; };
void main() {
    c = texture(t, vec2(0.5));
}
