// sampler2DArray with texture(sampler2DArray, vec3). GLSL 1.30 §4.1.7 "Samplers"
// mesa: accept
#version 130
uniform sampler2DArray s;
void main() {
    gl_FragColor = texture(s, vec3(0.5, 0.5, 0.0));
}
