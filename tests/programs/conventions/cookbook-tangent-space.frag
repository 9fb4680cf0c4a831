// Cookbook family: shading in tangent space, the colour from a texture, the normal bent along the tangent.
#version 400
in vec3 LightDir;
in vec2 TexCoord;
in vec3 ViewDir;
uniform sampler2D ColorTex;
struct LightInfo {
    vec4 Position;
    vec3 L;
    vec3 La;
};
uniform LightInfo Light;
struct MaterialInfo {
    vec3 Ks;
    float Shininess;
};
uniform MaterialInfo Material;
layout (location = 0) out vec4 FragColor;
void main() {
    // A ridge every tenth of u: the normal tilts along the tangent.
    float ridge = sin(TexCoord.x * 62.83);
    vec3 norm = normalize(vec3(0.4 * ridge, 0.0, 1.0));
    vec3 texColor = texture(ColorTex, TexCoord).rgb;
    vec3 s = normalize(LightDir);
    float sDotN = max(dot(s, norm), 0.0);
    vec3 diffuse = texColor * sDotN;
    vec3 spec = vec3(0.0);
    if (sDotN > 0.0) {
        vec3 h = normalize(normalize(ViewDir) + s);
        spec = Material.Ks * pow(max(dot(h, norm), 0.0), Material.Shininess);
    }
    FragColor = vec4(Light.La * texColor + Light.L * (diffuse + spec), 1.0);
}
