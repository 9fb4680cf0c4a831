// Input declared, unread in the FS, VS declares it with another type and writes it (link checks types of declared-but-unused?).
// mesa: reject: error: vertex shader output `v' declared as type `vec3', but fragment shader input declared as type `vec4'
#version 150
out vec3 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec3(1.0);
}
