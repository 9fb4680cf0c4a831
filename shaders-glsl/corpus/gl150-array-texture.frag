// GLSL 1.50: input interface block with a different instance name, sampler2DArray texture(), textureSize(), textureProj(), GL_core_profile.
#version 150

uniform sampler2DArray Atlas;
uniform sampler2D Projector;

in VertexData {
    vec2 uv;
    float layer;
    vec4 projCoord;
} vin;

out vec4 FragColor;

void main()
{
    vec4 base = texture(Atlas, vec3(vin.uv, vin.layer));
    ivec3 size = textureSize(Atlas, 0);
    vec4 proj = vin.projCoord.w > 0.0 ? textureProj(Projector, vin.projCoord) : vec4(0.0);
#ifdef GL_core_profile
    float layers = float(size.z);
#else
    float layers = 1.0;
#endif
    FragColor = vec4(base.rgb + proj.rgb * proj.a, base.a) * (vin.layer + 1.0) / layers;
}
