// usampler1DArray with texture(usampler1DArray, vec2) returns uvec4. GLSL 3.30 §4.1.7 "Samplers"
// mesa: accept
#version 330
out vec4 c;
uniform usampler1DArray s;
void main() {
    uvec4 r = texture(s, vec2(0.5, 1.0));
    c = vec4(r);
}
