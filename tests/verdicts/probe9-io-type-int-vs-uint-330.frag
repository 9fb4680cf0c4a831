// Same name: flat int out in VS, flat uint in FS (link error).
// mesa: reject: error: vertex shader output `v' declared as type `int', but fragment shader input declared as type `uint'
#version 330
flat in uint v;
out vec4 fragColor;
void main() {
    fragColor = vec4(float(v));
}
