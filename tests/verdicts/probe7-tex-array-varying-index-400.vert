// A sampler array indexed with a flat input: not dynamically uniform in general, but compilers cannot tell. GLSL 4.00 §4.1.7 "Samplers"
// mesa: accept
#version 400
flat out int i;
void main() {
    i = 1;
    gl_Position = vec4(0.0);
}
