// gl_FragColor and gl_FragData both written (GLSL §7.2: error).
// mesa: reject: 0:0(0): error: fragment shader writes to both `gl_FragColor' and `gl_FragData'
#version 110
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
