// gl_FragData in a core profile (removed; error).
// mesa: accept
#version 150
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
