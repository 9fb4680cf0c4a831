// Same name: mat2 out in VS, vec4 in FS (link error).
// mesa: reject: error: vertex shader output `v' declared as type `mat2', but fragment shader input declared as type `vec4'
#version 150
out mat2 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = mat2(1.0);
}
