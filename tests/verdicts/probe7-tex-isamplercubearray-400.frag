// isamplerCubeArray with texture returns ivec4. GLSL 4.00 §4.1.7 "Samplers"
// mesa: accept
#version 400
out vec4 c;
uniform isamplerCubeArray s;
void main() {
    ivec4 r = texture(s, vec4(0.0, 0.0, 1.0, 0.0));
    c = vec4(r);
}
