// an array of sampler2DShadow indexed at run time, with gather. GLSL 4.00 §4.1.7
// mesa: accept
#version 400
uniform sampler2DShadow s[3];
uniform int k;
in vec3 q;
out vec4 c;
void main() { c = vec4(texture(s[k], q)) + textureGather(s[k], q.xy, q.z) + vec4(textureProj(s[2 - k], vec4(q, 1.0))); }
