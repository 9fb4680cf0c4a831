// shadow2DProjLod in a 1.10 fragment shader: vertex-only. GLSL 1.10 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(17): error: no function with name 'shadow2DProjLod'
#version 110
uniform sampler2DShadow s;
void main() {
    gl_FragColor = shadow2DProjLod(s, vec4(0.5, 0.5, 0.5, 1.0), 0.0);
}
