// sampler1DArrayShadow with texture(sampler1DArrayShadow, vec3) returning float. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler1DArrayShadow s;
void main() {
    gl_FragColor = vec4(texture(s, vec3(0.5, 0.0, 0.5)));
}
