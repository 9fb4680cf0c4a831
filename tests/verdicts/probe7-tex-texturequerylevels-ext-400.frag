// GL_ARB_texture_query_levels brings textureQueryLevels to 4.00. ARB_texture_query_levels
// mesa: accept
#version 400
#extension GL_ARB_texture_query_levels : require
out vec4 c;
uniform sampler2D s;
void main() {
    int n = textureQueryLevels(s);
    c = vec4(float(n));
}
