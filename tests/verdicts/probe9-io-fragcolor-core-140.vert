// gl_FragColor in a core profile (removed after 1.30; error).
// mesa: accept
#version 140
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
