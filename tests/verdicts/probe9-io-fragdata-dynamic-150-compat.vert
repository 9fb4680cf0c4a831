// gl_FragData written with a dynamic (uniform) index (GLSL 1.10 §7.2: allowed? index must be constant in ES only).
// mesa: accept
#version 150 compatibility
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
