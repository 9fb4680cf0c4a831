// sampler2DArrayShadow with texture(sampler2DArrayShadow, vec4) returning float. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler2DArrayShadow s;
void main() {
    gl_FragColor = vec4(texture(s, vec4(0.5, 0.5, 0.0, 0.5)));
}
