// GLSL 1.10: a sampler uniform literally named "texture", texture2D(texture, gl_TexCoord[0].st), gl_FragColor.
#version 110

uniform sampler2D texture;
uniform float Brightness;

void main()
{
    vec4 c = texture2D(texture, gl_TexCoord[0].st);
    gl_FragColor = vec4(c.rgb * Brightness, c.a);
}
