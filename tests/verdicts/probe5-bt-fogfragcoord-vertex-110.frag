// gl_FogFragCoord written from gl_FogCoord * 2.0, read in the fragment shader. GLSL 1.10 §7.6 "Varying Variables"
// mesa: accept
#version 110
void main() {
    gl_FragColor = vec4(gl_FogFragCoord * 0.5);
}
