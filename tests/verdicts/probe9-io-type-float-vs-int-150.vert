// Same name: float out in VS, flat int in FS (link error).
// mesa: reject: error: vertex shader output `v' declared as type `float', but fragment shader input declared as type `int'
#version 150
out float v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = 1.0;
}
