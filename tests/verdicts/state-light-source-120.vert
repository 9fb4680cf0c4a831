// The fixed-function lighting state is built-in uniforms in GLSL 1.20 (section 7.5)
// mesa: accept
#version 120
varying vec4 colour;
void main() {
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    float d = max(dot(n, normalize(gl_LightSource[0].position.xyz)), 0.0);
    colour = gl_FrontLightModelProduct.sceneColor + gl_FrontLightProduct[0].diffuse * d + gl_FrontMaterial.emission;
    gl_Position = ftransform();
}
