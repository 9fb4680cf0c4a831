// user functions overloaded on samplerCube and samplerCubeArray. GLSL 4.00 §6.1
// mesa: accept
#version 400
uniform samplerCube a;
uniform samplerCubeArray b;
out vec4 c;
vec4 look(samplerCube t) { return texture(t, vec3(1.0)); }
vec4 look(samplerCubeArray t) { return texture(t, vec4(1.0)); }
void main() { c = look(a) + look(b); }
