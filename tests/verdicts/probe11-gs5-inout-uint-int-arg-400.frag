// an int variable for an inout uint parameter. GLSL 4.00 §6.1.1
// mesa: reject: 0:6(26): error: no matching function for call to `bump(int)'; candidates are:
#version 400
out vec4 c;
void bump(inout uint x) { x += 1u; }
void main() { int k = 2; bump(k); c = vec4(float(k)); }
