// textureQueryLod (4.00's spelling) with only GL_ARB_texture_query_lod enabled. ARB_texture_query_lod
// mesa: reject: 0:8(11): error: no function with name 'textureQueryLod'
#version 330
#extension GL_ARB_texture_query_lod : require
out vec4 c;
uniform sampler2D s;
void main() {
    vec2 l = textureQueryLod(s, vec2(0.5));
    c = vec4(l, 0.0, 1.0);
}
