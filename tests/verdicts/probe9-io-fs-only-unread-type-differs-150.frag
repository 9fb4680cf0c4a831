// Input declared, unread in the FS, VS declares it with another type and writes it (link checks types of declared-but-unused?).
// mesa: reject: error: vertex shader output `v' declared as type `vec3', but fragment shader input declared as type `vec4'
#version 150
in vec4 v;
out vec4 fragColor;
void main() {
    fragColor = vec4(1.0);
}
