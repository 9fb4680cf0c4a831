// usampler3D with texture returns uvec4. GLSL 1.30 §4.1.7 "Samplers"
// mesa: accept
#version 130
uniform usampler3D s;
void main() {
    uvec4 r = texture(s, vec3(0.5));
    gl_FragColor = vec4(r);
}
