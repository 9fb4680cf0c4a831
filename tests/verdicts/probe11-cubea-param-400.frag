// cube-array samplers passed to a function. GLSL 4.00 §6.1
// mesa: accept
#version 400
uniform samplerCubeArray s;
uniform samplerCubeArrayShadow t;
in vec4 q;
out vec4 c;
vec4 both(samplerCubeArray a, samplerCubeArrayShadow b, vec4 p) { return textureLod(a, p, 0.0) * texture(b, p, 0.5); }
void main() { c = both(s, t, q); }
