// Same name: flat int out in VS, flat uint in FS (link error).
// mesa: reject: error: vertex shader output `v' declared as type `int', but fragment shader input declared as type `uint'
#version 330
flat out int v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = 1;
}
