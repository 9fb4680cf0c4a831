// Same name: float out in VS, flat int in FS (link error).
// mesa: reject: error: vertex shader output `v' declared as type `float', but fragment shader input declared as type `int'
#version 150
flat in int v;
out vec4 fragColor;
void main() {
    fragColor = vec4(float(v));
}
