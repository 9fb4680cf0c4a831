// isamplerCube with texture returns ivec4. GLSL 1.30 §4.1.7 "Samplers"
// mesa: accept
#version 130
uniform isamplerCube s;
void main() {
    ivec4 r = texture(s, vec3(0.0, 0.0, 1.0));
    gl_FragColor = vec4(r);
}
