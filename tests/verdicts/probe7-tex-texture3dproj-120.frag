// texture3DProj(sampler3D, vec4). GLSL 1.20 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 120
uniform sampler3D s;
void main() {
    gl_FragColor = texture3DProj(s, vec4(0.5, 0.5, 0.5, 1.0));
}
