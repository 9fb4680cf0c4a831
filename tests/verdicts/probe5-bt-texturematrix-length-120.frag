// gl_TextureMatrix.length() is gl_MaxTextureCoords. GLSL 1.20 §7.5 "Built-In Uniform State"
// mesa: accept
#version 120
void main() {
    int n = gl_TextureMatrix.length() - gl_MaxTextureCoords;
    gl_FragColor = gl_TextureMatrix[0][0] + vec4(float(n));
}
