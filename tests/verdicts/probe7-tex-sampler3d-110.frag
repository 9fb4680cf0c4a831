// sampler3D with texture3D. GLSL 1.10 §4.1.7 "Samplers"
// mesa: accept
#version 110
uniform sampler3D s;
void main() {
    gl_FragColor = texture3D(s, vec3(0.5));
}
