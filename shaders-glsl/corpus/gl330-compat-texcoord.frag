// GLSL 3.30 compatibility: texture() on gl_TexCoord[0] written to gl_FragColor.
#version 330 compatibility

uniform sampler2D Diffuse;
uniform vec4 Tint = vec4(1.0);

void main()
{
    gl_FragColor = texture(Diffuse, gl_TexCoord[0].st) * Tint;
}
