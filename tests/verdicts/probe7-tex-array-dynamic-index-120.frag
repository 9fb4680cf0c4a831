// A sampler array indexed with a uniform: 120 says nothing against it (1.30 makes it an error). GLSL 120 §4.1.7 "Samplers"
// mesa: accept
#version 120
uniform sampler2D s[2];
uniform int i;
void main() {
    gl_FragColor = texture2D(s[i], vec2(0.5));
}
