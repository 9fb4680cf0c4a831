// Nine fragment outputs without locations (more than gl_MaxDrawBuffers = 8; link error).
// mesa: reject: error: too many fragment shader outputs (max 8)
#version 150
out vec4 o0;
out vec4 o1;
out vec4 o2;
out vec4 o3;
out vec4 o4;
out vec4 o5;
out vec4 o6;
out vec4 o7;
out vec4 o8;
void main() {
    o0 = vec4(0.0);
    o1 = vec4(1.0);
    o2 = vec4(2.0);
    o3 = vec4(3.0);
    o4 = vec4(4.0);
    o5 = vec4(5.0);
    o6 = vec4(6.0);
    o7 = vec4(7.0);
    o8 = vec4(8.0);
}
