// `float f = gl_PrimitiveID;`: an implicit int-to-float conversion. GLSL 1.50 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 150
out vec4 c;
void main() {
    float f = gl_PrimitiveID;
    c = vec4(f);
}
