// Same name: mat2 out in VS, vec4 in FS (link error).
// mesa: reject: error: vertex shader output `v' declared as type `mat2', but fragment shader input declared as type `vec4'
#version 150
in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = v;
}
