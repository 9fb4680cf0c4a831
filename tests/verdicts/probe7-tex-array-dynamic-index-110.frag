// A sampler array indexed with a uniform: 110 says nothing against it (1.30 makes it an error). GLSL 110 §4.1.7 "Samplers"
// mesa: accept
#version 110
uniform sampler2D s[2];
uniform int i;
void main() {
    gl_FragColor = texture2D(s[i], vec2(0.5));
}
