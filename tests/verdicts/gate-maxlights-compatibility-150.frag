// gl_MaxLights stays in the compatibility profile. GLSL 1.50 §7.4 "Built-In Constants" (compatibility)
// mesa: accept
#version 150 compatibility
out vec4 colour;
void main() {
    colour = vec4(float(gl_MaxLights));
}
