// samplerCubeArray with texture(samplerCubeArray, vec4). GLSL 4.00 §4.1.7 "Samplers"
// mesa: accept
#version 400
out vec4 c;
uniform samplerCubeArray s;
void main() {
    c = texture(s, vec4(0.0, 0.0, 1.0, 0.0));
}
