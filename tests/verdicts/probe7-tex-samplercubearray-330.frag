// samplerCubeArray arrives in 4.00 (3.30 needs GL_ARB_texture_cube_map_array). GLSL 4.00 §4.1.7 "Samplers"
// mesa: reject: 0:5(26): error: syntax error, unexpected NEW_IDENTIFIER, expecting '{'
#version 330
out vec4 c;
uniform samplerCubeArray s;
void main() {
    c = texture(s, vec4(0.0, 0.0, 1.0, 0.0));
}
