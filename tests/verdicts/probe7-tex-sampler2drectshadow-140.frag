// sampler2DRectShadow with texture(sampler2DRectShadow, vec3) returning float. GLSL 1.40 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 140
out vec4 c;
uniform sampler2DRectShadow s;
void main() {
    c = vec4(texture(s, vec3(1.0, 1.0, 0.5)));
}
