// gl_FragData in a core profile (removed; error).
// mesa: accept
#version 150
void main() {
    gl_FragData[0] = vec4(1.0);
}
