// An integer literal wider than 32 bits from GLSL 1.30 on: "a compile-time error to provide a literal integer whose bit pattern cannot fit in 32 bits". GLSL 1.30 §4.1.3
// mesa: reject: 0:5(23): error: literal value `0x100000000' out of range
#version 130
out vec4 c;
void main() { int i = 0x100000000; c = vec4(float(i)); }
