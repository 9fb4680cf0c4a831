// gl_FragColor in a core profile (removed after 1.30; error).
// mesa: accept
#version 330
void main() {
    gl_FragColor = vec4(1.0);
}
