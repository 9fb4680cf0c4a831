// Streams generated from the mesh: the tangent frame as a colour, stripes along the second texture coordinates.
#version 330 core
in vec3 FrameColor;
in vec2 Detail;
out vec4 FragColor;
void main() {
    float stripe = step(0.5, fract(Detail.x));
    FragColor = vec4(FrameColor * (0.6 + 0.4 * stripe), 1.0);
}
