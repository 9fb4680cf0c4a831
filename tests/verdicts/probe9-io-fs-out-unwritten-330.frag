// A fragment output declared and never written (allowed, undefined).
// mesa: accept
#version 330
out vec4 o;
void main() {

}
