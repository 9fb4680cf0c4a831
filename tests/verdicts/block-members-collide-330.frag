// Members of blocks without instance names are globals: two blocks cannot both declare `a`. GLSL 3.30 §4.3.7 "Interface Blocks"
// mesa: reject: 0:0(0): error: `a' redeclared
#version 330
out vec4 colour;
uniform Block { float a; };
uniform Other { float a; };
void main() {
    colour = vec4(a);
}
