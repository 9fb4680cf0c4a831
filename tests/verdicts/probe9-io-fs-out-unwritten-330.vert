// A fragment output declared and never written (allowed, undefined).
// mesa: accept
#version 330
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
