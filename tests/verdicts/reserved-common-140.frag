// `common` is reserved from 1.30. GLSL 1.40 §3.6 "Keywords"
// mesa: reject: 0:5(8): error: illegal use of reserved word `common'
#version 140
void main() {
    float common = 0.5;
    gl_FragColor = vec4(common);
}
