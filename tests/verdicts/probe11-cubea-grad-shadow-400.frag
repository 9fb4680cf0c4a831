// textureGrad has no samplerCubeArrayShadow form. GLSL 4.00 §8.9
// mesa: reject: 0:7(24): error: no matching function for call to `textureGrad(samplerCubeArrayShadow, vec4, float, vec3, vec3)'; candidates are:
#version 400
uniform samplerCubeArrayShadow s;
in vec4 q;
out vec4 c;
void main() { c = vec4(textureGrad(s, q, 0.5, vec3(1.0), vec3(1.0))); }
