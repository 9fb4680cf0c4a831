// No #version line (GLSL 1.10): interpolated gl_Color in the fragment shader, gl_FragColor, a varying.
varying vec3 vNormal;
uniform float Ambient;

void main()
{
    vec3 tint = abs(normalize(vNormal)) * 0.1 * Ambient;
    gl_FragColor = vec4(gl_Color.rgb + tint, gl_Color.a);
}
