#version 330 compatibility
// expect-error: 6:5 both
out vec4 FragColor;
void main() {
    FragColor = vec4(1.0);
    gl_FragColor = vec4(0.5);
}
