// The last label of a switch must be followed by a statement. GLSL 1.30 §6.2 "Selection"
// mesa: reject: 0:7(23): error: syntax error, unexpected '}'
#version 130
out vec4 colour;
uniform int k;
void main() {
    switch (k) { case 0: }
    colour = vec4(0.0);
}
