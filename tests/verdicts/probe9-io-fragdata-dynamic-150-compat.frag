// gl_FragData written with a dynamic (uniform) index (GLSL 1.10 §7.2: allowed? index must be constant in ES only).
// mesa: accept
#version 150 compatibility
uniform int k;
void main() {
    gl_FragData[k] = vec4(1.0);
}
