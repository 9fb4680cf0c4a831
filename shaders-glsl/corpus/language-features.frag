// GLSL 3.30 core: switch, while with continue, struct constructor, mod/clamp/step/mix/smoothstep/inversesqrt/refract/transpose/inverse, int() casts.
#version 330 core
precision mediump float;

struct Ring {
    vec3 color;
    float radius;
    int count;
};

const Ring kRing = Ring(vec3(1.0, 0.6, 0.1), 0.3, 5);

uniform mat3 uBasis;

flat in int vSteps;
in vec4 vData;

out vec4 FragColor;

float rings(vec2 p, Ring r)
{
    float d = length(p);
    float acc = 0.0;
    int i = 0;
    while (i < r.count) {
        i++;
        if (mod(float(i), 2.0) == 0.0)
            continue;
        acc += smoothstep(r.radius * float(i) * 0.2, r.radius * float(i) * 0.2 + 0.02, d);
    }
    return acc / float(r.count);
}

void main()
{
    vec3 base;
    switch (vSteps) {
    case 0:
        base = vec3(0.2);
        break;
    case 1:
        base = kRing.color;
        break;
    default:
        base = kRing.color.bgr;
        break;
    }
    vec2 p = vData.zw;
    float r = rings(p, Ring(base, kRing.radius, kRing.count + int(vData.y)));
    vec3 n = vec3(p, 1.0) * inversesqrt(dot(p, p) + 1.0);
    vec3 bent = refract(vec3(0.0, 0.0, -1.0), n, 0.75);
    mat3 b = transpose(inverse(uBasis));
    vec3 c = mix(base, abs(b * bent), step(0.5, r));
    FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
