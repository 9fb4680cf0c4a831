// main returns void. GLSL 3.30 §7 "Built-in Variables" / §6.1
// mesa: reject: 0:5(5): error: main() must return void
#version 330
out vec4 colour;
int main() {
    colour = vec4(0.0);
    return 0;
}
