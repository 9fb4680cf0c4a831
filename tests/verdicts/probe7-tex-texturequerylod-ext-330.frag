// GL_ARB_texture_query_lod's name is textureQueryLOD. ARB_texture_query_lod
// mesa: accept
#version 330
#extension GL_ARB_texture_query_lod : require
out vec4 c;
uniform sampler2D s;
void main() {
    vec2 l = textureQueryLOD(s, vec2(0.5));
    c = vec4(l, 0.0, 1.0);
}
