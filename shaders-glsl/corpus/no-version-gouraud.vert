// No #version line (GLSL 1.10): gl_Vertex, gl_Normal, gl_Color, gl_NormalMatrix, gl_ModelViewProjectionMatrix, gl_FrontColor, per-vertex diffuse.
uniform vec3 LightDir;
uniform float Ambient;
varying vec3 vNormal;

void main()
{
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    float d = max(dot(n, normalize(LightDir)), 0.0);
    vNormal = n;
    gl_FrontColor = vec4(gl_Color.rgb * (Ambient + d), gl_Color.a);
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
