// textureLod has no samplerCubeArrayShadow form. GLSL 4.00 §8.9
// mesa: reject: 0:7(24): error: no matching function for call to `textureLod(samplerCubeArrayShadow, vec4, float, float)'; candidates are:
#version 400
uniform samplerCubeArrayShadow s;
in vec4 q;
out vec4 c;
void main() { c = vec4(textureLod(s, q, 0.5, 0.0)); }
