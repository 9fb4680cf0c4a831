// The compatibility profile keeps the fixed-function state: gl_Fog under #version 330 compatibility
// mesa: accept
#version 330 compatibility
out vec4 colour;
void main() {
    float f = clamp((gl_Fog.end - gl_FragCoord.z) * gl_Fog.scale, 0.0, 1.0);
    colour = mix(gl_Fog.color, vec4(1.0), f) * gl_TextureMatrix[0][0];
}
